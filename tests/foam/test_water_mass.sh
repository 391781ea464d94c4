#!/bin/bash
# The suite's solver keeps the water's mass through cavitation: the coarse
# impact with the cavitation floor on, to 0.01 s (the short term), in a
# domain tall enough (1 m) that no water leaves by the top, holds its water
# mass (the waterMass integral of alpha.water rho.water) to 0.1 % of the
# first step's, while hundreds of its water cells sit below p_vapour.
# (Measured: -0.025 %; Debian's solver, clipping at pMin, +1.25 % on the
# 0.75 m domain.) Skipped (77) where the suite's solver was not built.
set -eu
root=$1 here=$2
. "$here/suite_solver.sh"
suite_solver_test
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/run" --end 0.01 \
    --set physics.pressure_floor=true --set geometry.height=1.0 > "$tmp/log"
log=$tmp/run/log.impactCompressibleInterFoam
[ -f "$log" ] || { echo "no $log: the suite's solver did not run"; exit 1; }
cavitated=$(awk '/^Cavitation: [0-9]+ water cells/ { if ($2 > m) m = $2 } END { print m + 0 }' "$log")
echo "largest number of water cells below p_vapour in one step: $cavitated"
[ "$cavitated" -ge 100 ] || { echo "the water hardly cavitated: the test would prove nothing"; exit 1; }
awk '!/^#/ { if (n++ == 0) first = $2; last = $2; t = $1 }
     END { rel = (last - first) / first
           printf "water mass %.9g -> %.9g (t = %s s): %+.4f %% (0.1 %%)\n", first, last, t, 100 * rel
           exit !(n > 1000 && t > 0.0099 && rel <= 1e-3 && rel >= -1e-3) }' \
    "$tmp/run/postProcessing/waterMass/0/volFieldValue.dat"

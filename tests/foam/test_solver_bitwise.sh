#!/bin/bash
# Without cavitation the suite's solver is Debian's compressibleInterFoam,
# operation for operation: the coarse impact (no [physics] pressure_floor)
# run by Allrun (the suite's solver) and again in a copy by Debian's solver
# leaves byte-identical fields at the end (U's solved components) and
# byte-identical function-object files. Skipped (77) where the suite's solver was not built.
set -eu
root=$1 here=$2
. "$here/suite_solver.sh"
suite_solver_test
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/own" --end 2e-4 > "$tmp/log.own"
grep -q "^application *impactCompressibleInterFoam;" "$tmp/own/system/controlDict" ||
    { echo "Allrun did not run the suite's solver"; exit 1; }
mkdir "$tmp/debian"
cp -r "$tmp/own/constant" "$tmp/own/system" "$tmp/own/0" "$tmp/debian/"
cd "$tmp/debian"
compressibleInterFoam > log.compressibleInterFoam 2>&1 || { tail -n 20 log.compressibleInterFoam; exit 1; }
end=$(ls -d "$tmp/own"/[0-9]* | awk -F/ '{ print $NF }' | sort -g | tail -n 1)
fail=0 n=0
for f in p p_rgh T alpha.water phi rho; do
    n=$((n + 1))
    cmp -s "$tmp/own/$end/$f" "$tmp/debian/$end/$f" || { echo "$end/$f differs"; fail=1; }
done
# U without its z component: the case is one cell thick with empty front and
# back, so U_z is not solved for and holds round-off (1e-23 m/s and below),
# which differs between the two builds in some cells.
xy() { sed -E 's/^\(([^ ]+) ([^ ]+) [^ )]+\)$/(\1 \2)/' "$1"; }
n=$((n + 1))
cmp -s <(xy "$tmp/own/$end/U") <(xy "$tmp/debian/$end/U") || { echo "$end/U (x, y) differs"; fail=1; }
for f in $(cd "$tmp/own/postProcessing" && find . -type f); do
    n=$((n + 1))
    cmp -s "$tmp/own/postProcessing/$f" "$tmp/debian/postProcessing/$f" || { echo "postProcessing/$f differs"; fail=1; }
done
echo "$n files compared at t = $end: $([ $fail -eq 0 ] && echo identical || echo DIFFERENT)"
exit $fail

#!/bin/bash
# Allrun on two ranks (decomposePar, mpirun, reconstructPar) gives the same
# wall pressure as the serial run, to 1e-4 of the Joukowsky pressure (the
# linear solvers are not bitwise the same on a split domain).
set -eu
root=$1 here=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/serial" --end 2e-4
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/np2" --np 2 --end 2e-4
[ -f "$tmp/np2/COMPLETE" ] && [ -d "$tmp/np2/processor1" ] || { echo "no parallel run"; exit 1; }
ls -d "$tmp"/np2/0.0* > /dev/null || { echo "reconstructPar wrote no time"; exit 1; }
pJ=$(awk '$1 == "pJ" { v = $2; sub(/;.*/, "", v); print v; exit }' "$tmp/serial/system/caseSettings")
paste "$tmp/serial/postProcessing/wallProbes/0/p" "$tmp/np2/postProcessing/wallProbes/0/p" | awk -v pJ="$pJ" '
    /^#/ { next }
    { n = NF / 2; for (i = 2; i <= n; i++) { d = $i - $(i + n); if (d < 0) d = -d; if (d > worst) worst = d } }
    END { printf "largest serial - 2-rank wall pressure difference: %.3g Pa\n", worst; exit !(worst <= 1e-4 * pJ) }'

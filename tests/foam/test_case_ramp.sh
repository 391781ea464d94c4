#!/bin/bash
# The coarse scene with the initial velocity ramped to zero over 3 cells at
# the wall ([foam] wall_ramp_cells = 3), read by compare: without the t = 0
# velocity jump the front carries no start-up overshoot, so the field peak at
# 3e-4 s (0.84 h0/c0, before the surface relief reaches the bed) sits within
# 2 % of the stopping-shock pressure of the linear perfectFluid water,
# p = rho0 v0 (v0 + sqrt(v0^2 + 4 c0^2)) / 2, and the bed plateau too: the
# mean of the bed probe over the tables' plateau window (0.1-0.9 h0/c0, to
# the end of the run), less its start by the 3-cell ramp's crossing time
# 3 cell / c0 (0.15 h0/c0), over which the ramped front rises.
set -eu
root=$1 here=$2
compare=${IMPACT_BUILD_DIR:?}/compare/compare
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/case" --end 3e-4 --set foam.wall_ramp_cells=3
grep -q '^wallRamp  *0.075;' "$tmp/case/system/caseSettings" || { echo "caseSettings has no 3-cell ramp"; exit 1; }
"$compare" report "$here/coarse.toml" --set foam.wall_ramp_cells=3 --foam "$tmp/case" --out "$tmp/tables" --no-figures
setting() { awk -v k="$1" '$1 == k { v = $2; sub(/;.*/, "", v); print v; exit }' "$tmp/case/system/caseSettings"; }
v0=$(setting v0) c0=$(setting c0) rho0=$(setting rho0) h0=$(setting h0)
jump=$(awk -v r="$rho0" -v v="$v0" -v c="$c0" 'BEGIN { printf "%.10g", r * v * (v + sqrt(v * v + 4 * c * c)) / 2 }')
ta=$(awk -v h="$h0" -v c="$c0" 'BEGIN { print h / c }')
t_ramp=$(awk -v d="$(setting wallRamp)" -v c="$c0" 'BEGIN { print d / c }')
fail=0
awk -F, -v jump="$jump" '
    $1 == "foam" && $3 + 0 == 0.0003 { found = 1; r = $4 / jump
        printf "field peak at 3e-4 s %.4g Pa vs stopping shock %.4g Pa (2 %%)\n", $4, jump }
    END { d = r - 1; if (d < 0) d = -d; exit !(found && d <= 0.02) }' "$tmp/tables/very_short.csv" || fail=1
awk -F, -v jump="$jump" -v ta="$ta" -v tr="$t_ramp" '
    NR > 1 && $1 >= 0.1 * ta + tr && $1 <= 0.9 * ta { s += $2; n++ }
    END { r = s / n / jump; printf "bed plateau %.4g Pa vs stopping shock %.4g Pa (2 %%)\n", s / n, jump
          d = r - 1; if (d < 0) d = -d; exit !(n > 10 && d <= 0.02) }' "$tmp/tables/wall_pressure_foam.csv" || fail=1
exit $fail

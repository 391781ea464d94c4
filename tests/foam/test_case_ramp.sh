#!/bin/bash
# The coarse scene with the initial velocity ramped to zero over 3 cells at
# the wall ([foam] wall_ramp_cells = 3): without the t = 0 velocity jump the
# front carries no start-up overshoot, so the field peak at 3e-4 s (0.84
# h0/c0, before the surface relief reaches the bed) sits within 2 % of the
# stopping-shock pressure of the linear perfectFluid water,
# p = rho0 v0 (v0 + sqrt(v0^2 + 4 c0^2)) / 2, and the bed plateau too.
set -eu
root=$1 here=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/case" --end 3e-4 --set foam.wall_ramp_cells=3
grep -q '^wallRamp  *0.075;' "$tmp/case/system/caseSettings" || { echo "caseSettings has no 3-cell ramp"; exit 1; }
cat "$tmp/case/summary.dat"
awk '
    $1 == "caseSettings" { next }
    { v[$1] = $2 }
    function check(ok, what) { printf "%-70s %s\n", what, ok ? "ok" : "FAILED"; if (!ok) bad = 1 }
    function abs(x) { return x < 0 ? -x : x }
    END {
        pJ = v["pJ"]; v0 = 10; c0 = 1400
        jump = pJ / c0 * (v0 + sqrt(v0 * v0 + 4 * c0 * c0)) / 2
        check(abs(v["peak_at_0.0003"] / jump - 1) <= 0.02,
              sprintf("field peak at 3e-4 s %.4g Pa vs stopping shock %.4g Pa (2 %%)", v["peak_at_0.0003"], jump))
        check(abs(v["plateau_bed"] / jump - 1) <= 0.02,
              sprintf("bed plateau %.4g Pa vs stopping shock %.4g Pa (2 %%)", v["plateau_bed"], jump))
        exit bad
    }' "$tmp/case/summary.dat"

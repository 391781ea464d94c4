#!/bin/bash
# A restarted run of the suite's solver repeats the straight one: the coarse
# impact (cavitation on) run straight for 30 steps, and run for 19 and
# restarted from the time folder written there, differ in p by at most
# 1e-6 p_J in every cell and at every wall probe at the end. (Measured: 1e-14
# of p after the first restarted step, where Debian's solver was 1.1e-3 p_J
# off; the round-off stays there until a cell's pos(alpha.water) in the
# pressure equation flips on it, which on this case happens at step 33.)
# Skipped (77) where the suite's solver was not built.
set -eu
root=$1 here=$2
. "$here/suite_solver.sh"
suite_solver_test
set_args=(--set physics.pressure_floor=true)
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/straight" --end 1.6e-4 "${set_args[@]}" > "$tmp/log.straight"
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/restart" --end 1e-4 "${set_args[@]}" > "$tmp/log.first"
setting() { awk -v k="$2" '$1 == k { v = $2; sub(/;.*/, "", v); print v; exit }' "$1/system/caseSettings"; }
end=$(setting "$tmp/straight" endTime) steps=$(setting "$tmp/straight" nSteps) pJ=$(setting "$tmp/straight" pJ)
cd "$tmp/restart"
# (sed, not foamDictionary -set, which writes the whole dictionary back at 6
# digits: deltaT among them)
sed -i "s/^startFrom .*/startFrom       latestTime;/; s/^endTime .*/endTime         $end;/; s/^writeInterval .*/writeInterval   $steps;/" system/controlDict
grep -q "^endTime         $end;" system/controlDict || { echo "cannot set endTime in system/controlDict"; exit 1; }
"$suite_solver" > log.restart 2>&1 || { tail -n 20 log.restart; exit 1; }
grep -q "^Restart: dgdt" log.restart || { echo "the restart did not read its state"; exit 1; }
last() { ls -d "$1"/[0-9]* | awk -F/ '{ print $NF }' | sort -g | tail -n 1; }
tA=$(last "$tmp/straight") tB=$(last "$tmp/restart")
[ "$tA" = "$tB" ] || { echo "end times differ: straight $tA, restarted $tB"; exit 1; }
values() {  # the internalField of a volScalarField file, one number a line
    awk '/^internalField/ { on = 1; next } on && /^\(/ { list = 1; next } list && /^\)/ { exit } list { print }' "$1"
}
fail=0
paste <(values "$tmp/straight/$tA/p") <(values "$tmp/restart/$tB/p") | awk -v pJ="$pJ" '
    { d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d; n++ }
    END { printf "p in %d cells at t = %s: largest difference %.3g Pa = %.3g p_J (1e-6)\n", n, "'"$tA"'", m, m / pJ
          exit !(n > 100 && m <= 1e-6 * pJ) }' || fail=1
# The wall probes at the last common sample
probe_row() { awk -v t="$2" '!/^#/ && ($1 - t < 1e-12 && t - $1 < 1e-12) { $1 = ""; print; exit }' "$1"; }
tp=$(awk '!/^#/ { t = $1 } END { print t }' "$tmp/restart/postProcessing/wallProbes/$(ls "$tmp/restart/postProcessing/wallProbes" | sort -g | tail -n 1)/p")
a=$(probe_row "$tmp/straight/postProcessing/wallProbes/0/p" "$tp")
b=$(probe_row "$tmp/restart/postProcessing/wallProbes/$(ls "$tmp/restart/postProcessing/wallProbes" | sort -g | tail -n 1)/p" "$tp")
[ -n "$a" ] && [ -n "$b" ] || { echo "no wall-probe row at t = $tp in both runs"; exit 1; }
paste <(echo "$a" | tr -s ' ' '\n' | sed '/^$/d') <(echo "$b" | tr -s ' ' '\n' | sed '/^$/d') | awk -v pJ="$pJ" -v t="$tp" '
    { d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d; n++ }
    END { printf "wall probes (%d) at t = %s: largest difference %.3g p_J (1e-6)\n", n, t, m / pJ
          exit !(n >= 1 && m <= 1e-6 * pJ) }' || fail=1
exit $fail

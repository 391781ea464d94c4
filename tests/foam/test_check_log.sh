#!/bin/bash
# foam_case/check-log on hand-made logs, one per check: each bad log fails
# naming its line and what is wrong, the good one passes, and a scan from a
# line on sees only what follows it.
set -u
root=$1
check=$root/foam_case/check-log
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
cat > "$tmp/caseSettings" <<'SETTINGS'
deltaT              1e-06;  // fixed time step [s]
endTime             3e-06;  // nSteps deltaT [s]
checkCourantMax     0.5;  // [checks] courant_max
checkPressureMax    2e6;  // pAmb + [checks] pressure_max pJ [Pa]
SETTINGS
step() {  # time courant pmax pmin residual: 14 lines, as the solver and the case's function objects write them
    printf 'Courant Number mean: 0.001 max: %s\nInterface Courant Number mean: 0 max: 0\nTime = %s\n\n' "$2" "$1"
    printf 'DICPCG:  Solving for p_rgh, Initial residual = %s, Final residual = 1e-12, No Iterations 3\n' "$5"
    printf 'fieldMinMax pressureMinMax write:\n    min(p) = %s in cell 1 at location (0 0 0)\n' "$4"
    printf '    max(p) = %s in cell 2 at location (1 0 0)\n\n' "$3"
    # runTimeControl pressureLimits: the band [0, 2e6] of caseSettings below
    awk -v hi="$3" -v lo="$4" 'BEGIN {
        print "runTimeControl pressureLimits output:"
        above = hi + 0 > 2e6; below = lo + 0 < 0
        printf "    minMax: maximum max(p): value = %s, threshold value = 2e+06, satisfied = %s\n", hi, above ? "true" : "false"
        if (above) { print "    minMax: above condition satisfied\n    Stopping calculation"; print ""; exit }
        printf "    minMax: minimum min(p): value = %s, threshold value = 0, satisfied = %s\n", lo, below ? "true" : "false"
        print below ? "    minMax: below condition satisfied\n    Stopping calculation" : "    Conditions not met"
        print ""
    }'
}
good() { step 1e-06 0.01 1.2e6 9.9e4 0.1; step 2e-06 0.01 1.3e6 9.9e4 0.1; step 3e-06 0.01 1.1e6 9.9e4 0.1; echo End; }
good > "$tmp/good.log"
expect() {  # name, pattern of the verdict (empty: passes), extra arguments...
    local name=$1 pattern=$2; shift 2
    local out rc
    out=$("$check" "$tmp/$name.log" "$tmp/caseSettings" "$@")
    rc=$?
    if [ -z "$pattern" ]; then
        if [ $rc -ne 0 ]; then echo "$name: exit $rc, expected a pass: $out"; fail=1; else echo "$name: passes ($out): ok"; fi
    elif [ $rc -ne 1 ]; then echo "$name: exit $rc, expected 1: $out"; fail=1
    elif ! [[ "$out" =~ $pattern ]]; then echo "$name: verdict '$out' does not match '$pattern'"; fail=1
    else echo "$name: $out: ok"; fi
}
expect good "" --final
{ step 1e-06 0.01 1.2e6 9.9e4 0.1; step 2e-06 0.9 1.3e6 9.9e4 0.1; } > "$tmp/courant.log"
expect courant '^courant.log:15: ST 1e-06 s: Courant number 0.9 above \[checks\] courant_max = 0.5: Courant Number mean'
{ step 1e-06 0.01 1.2e6 9.9e4 0.1; step 2e-06 0.01 2.5e6 9.9e4 0.1; } > "$tmp/pressure.log"
expect pressure '^pressure.log:25: ST 2e-06 s: pressure 2.5e6 Pa above the limit 2e6 Pa .*minMax: maximum max\(p\): value = 2.5e6'
{ step 1e-06 0.01 1.2e6 -3e2 0.1; } > "$tmp/negative.log"
expect negative '^negative.log:12: ST 1e-06 s: pressure -3e2 Pa below zero'
{ step 1e-06 0.01 1.2e6 9.9e4 nan; } > "$tmp/nan-residual.log"
expect nan-residual '^nan-residual.log:5: ST 1e-06 s: a number is not finite: DICPCG'
{ step 1e-06 0.01 -nan 9.9e4 0.1; } > "$tmp/nan-pressure.log"
expect nan-pressure '^nan-pressure.log:8: ST 1e-06 s: a number is not finite:     max\(p\) = -nan'
{ step 1e-06 0.01 inf 9.9e4 0.1; } > "$tmp/inf-pressure.log"
expect inf-pressure '^inf-pressure.log:8: .*not finite'
{ step 1e-06 0.01 1.2e6 9.9e4 0.1; printf '\n--> FOAM FATAL ERROR:\nMaximum number of iterations exceeded\n'; } > "$tmp/fatal.log"
expect fatal '^fatal.log:16: ST 1e-06 s: the solver stopped with an error: --> FOAM FATAL ERROR:'
{ step 1e-06 0.01 1.2e6 9.9e4 0.1; step 2e-06 0.01 1.3e6 9.9e4 0.1; } > "$tmp/short.log"
expect short '^short.log:28: ST 2e-06 s: the log stops before the end time 3e-06 s' --final
good | grep -v '^End$' > "$tmp/no-end.log"
expect no-end 'ST 3e-06 s: the log stops before the end time.*no "End"' --final
# Information lines are not numbers
{ step 1e-06 0.01 1.2e6 9.9e4 0.1; echo "Information: infinite loops are avoided"; } > "$tmp/words.log"
expect words ""
# A scan from a line on: the Courant violation at line 15 is behind it, and
# the time reached comes in with --from.
at16=$(head -n 15 "$tmp/courant.log" | wc -c)
size=$(wc -c < "$tmp/courant.log")
expect courant "" --from 16 1e-06 "$at16"
out=$("$check" "$tmp/courant.log" "$tmp/caseSettings" --from 16 1e-06 "$at16")
[ "$out" = "29 2e-06 $size" ] || { echo "scan from line 16: '$out', expected '29 2e-06 $size'"; fail=1; }
# A last line still being written is not read
partial_tail='Courant Number mean: 0.001 max: 2'
{ step 1e-06 0.01 1.2e6 9.9e4 0.1; printf '%s' "$partial_tail"; } > "$tmp/partial.log"
expect partial ""
# and the next scan starts at it: the line and the byte where it begins
out=$("$check" "$tmp/partial.log" "$tmp/caseSettings")
whole=$(($(wc -c < "$tmp/partial.log") - ${#partial_tail}))
[ "$out" = "15 1e-06 $whole" ] || { echo "scan of a log being written: '$out', expected '15 1e-06 $whole'"; fail=1; }
# once the line ends it is read: its Courant number is above the limit
printf '\n' >> "$tmp/partial.log"
out=$("$check" "$tmp/partial.log" "$tmp/caseSettings" --from 15 1e-06 "$whole")
case "$out" in "partial.log:15: ST 1e-06 s: Courant number 2 above"*) ;; *) echo "the ended line: '$out'"; fail=1 ;; esac
# Bad arguments
"$check" "$tmp/none.log" "$tmp/caseSettings" > /dev/null 2>&1; [ $? -eq 2 ] || { echo "missing log: expected exit 2"; fail=1; }
: > "$tmp/empty"
"$check" "$tmp/good.log" "$tmp/empty" > /dev/null 2>&1; [ $? -eq 2 ] || { echo "settings without the limits: expected exit 2"; fail=1; }
exit $fail

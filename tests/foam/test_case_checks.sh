#!/bin/bash
# The run checks of the OpenFOAM case on real runs of the coarse scene: a
# pressure band the impact exceeds and a Courant limit below the flow's stop
# the solver at once, naming the log line; a solver killed mid-run fails the
# stage naming the last line it wrote. None leaves a COMPLETE marker.
set -u
root=$1 here=$2
. "$here/suite_solver.sh"  # app: the compressible solver Allrun runs
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
end=5e-3  # about 10 s of solver time: the 2 s watcher must stop it long before
expect_stop() {  # name, pattern of the verdict, Allrun arguments...
    local name=$1 pattern=$2; shift 2
    "$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/$name" --end $end "$@" > "$tmp/$name.out" 2>&1
    local rc=$?
    local reached
    reached=$(awk '/^Time = / { t = $3 } END { print t + 0 }' "$tmp/$name/log.$app" 2>/dev/null)
    if [ $rc -eq 0 ]; then echo "$name: Allrun exited 0"; fail=1
    elif ! grep -Eq "$pattern" "$tmp/$name.out"; then echo "$name: message does not match '$pattern'"; fail=1
    elif ! grep -Eq "$pattern" "$tmp/$name/log.checks"; then echo "$name: log.checks does not match '$pattern'"; fail=1
    elif [ -e "$tmp/$name/COMPLETE" ]; then echo "$name: COMPLETE written"; fail=1
    else echo "$name: exit $rc, stopped at ST $reached s of $end s: ok"; fi
    tail -n 2 "$tmp/$name.out"
}
# The impact's field peak is about 1.1 p_J at the bed corner: a band of
# 0.5 p_J is crossed within the first 3e-5 s. The watcher checks every 2 s,
# so the solver must stop long before the end.
expect_stop pressure 'log\.'"$app"':[0-9]+: ST [0-9.e+-]+ s: pressure [0-9.e+]+ Pa above the limit 7100000 Pa' \
    --set checks.pressure_max=0.5
# The flow Courant number is v0 dt/dx = 0.0021: a limit of 0.001 fails on the
# first Courant line, before the time loop.
expect_stop courant 'log\.'"$app"':[0-9]+: ST 0 s: Courant number 0\.00214[0-9]* above \[checks\] courant_max = 0\.001' \
    --set checks.courant_max=0.001
for name in pressure courant; do
    reached=$(awk '/^Time = / { t = $3 } END { print t + 0 }' "$tmp/$name/log.$app")
    awk -v t="$reached" -v e=$end 'BEGIN { exit !(t < 0.5 * e) }' ||
        { echo "$name: the solver ran on to ST $reached s"; fail=1; }
done

# A solver killed mid-run: the stage fails on the log that stops short.
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/killed" --end $end > "$tmp/killed.out" 2>&1 &
allrun=$!
for _ in $(seq 1 300); do
    grep -q '^Time = ' "$tmp/killed/log.$app" 2>/dev/null && break
    sleep 0.1
done
pkill -KILL -f "^$app" || echo "killed: no solver found to kill"
wait $allrun
rc=$?
if [ $rc -eq 0 ]; then echo "killed: Allrun exited 0"; fail=1
elif ! grep -Eq 'log\.'"$app"':[0-9]+: ST [0-9.e+-]+ s: the log stops before the end time' "$tmp/killed.out"; then
    echo "killed: the message does not name the log's last line"; fail=1
elif [ -e "$tmp/killed/COMPLETE" ]; then echo "killed: COMPLETE written"; fail=1
else echo "killed: exit $rc: ok"; fi
tail -n 2 "$tmp/killed.out"
exit $fail

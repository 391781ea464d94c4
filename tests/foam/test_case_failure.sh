#!/bin/bash
# A failure stops Allrun with a non-zero exit naming the failing log, and no
# COMPLETE marker: (1) a scene override the scene library refuses, (2) a
# corrupted dictionary in a copy of the template, (3) an unknown scheme the
# solver stops on (the run checks name the FATAL line of its log).
set -u
root=$1 here=$2
. "$here/suite_solver.sh"  # app: the compressible solver Allrun runs
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect_failure() {  # name, log expected in the message, command...
    local name=$1 log=$2; shift 2
    "$@" > "$tmp/$name.out" 2>&1
    local rc=$?
    if [ $rc -eq 0 ]; then echo "$name: Allrun exited 0"; fail=1
    elif ! grep -q "$log" "$tmp/$name.out"; then echo "$name: message does not name $log"; fail=1
    elif ls "$tmp"/"$name"/COMPLETE > /dev/null 2>&1; then echo "$name: COMPLETE written"; fail=1
    else echo "$name: exit $rc, names $log: ok"; fi
    tail -n 5 "$tmp/$name.out"
}
expect_failure bad-scene log.foam-settings \
    "$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/bad-scene" --set foam.cell=0.5
cp -r "$root/foam_case" "$tmp/template"
printf 'functions\n{\n    broken\n' >> "$tmp/template/system/controlDict"
expect_failure broken-dict log.blockMesh \
    "$tmp/template/Allrun" "$here/coarse.toml" --out "$tmp/broken-dict" --end 1e-4
cp -r "$root/foam_case" "$tmp/template2"
sed -i 's/div(rhoPhi,U) .*/div(rhoPhi,U)   Gauss noSuchScheme;/' "$tmp/template2/system/fvSchemes"
expect_failure broken-scheme log.$app \
    "$tmp/template2/Allrun" "$here/coarse.toml" --out "$tmp/broken-scheme" --end 1e-4
# ... and the run checks name the error's line in the log
grep -Eq 'log\.'"$app"':[0-9]+: ST [0-9.e+-]+ s: the solver stopped with an error: --> FOAM FATAL' \
    "$tmp/broken-scheme.out" || { echo "broken-scheme: the FATAL error's log line is not named"; fail=1; }
exit $fail

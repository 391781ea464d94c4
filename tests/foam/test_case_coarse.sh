#!/bin/bash
# The real Allrun on the coarse scene: the bed probe holds a plateau within
# 5 % of the Joukowsky pressure before h0/c0, and the water volume (and mass)
# is conserved to 0.1 % over that window. Runs in a temporary folder.
set -eu
root=$1 here=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/case"
[ -f "$tmp/case/COMPLETE" ] || { echo "no COMPLETE marker"; exit 1; }
cat "$tmp/case/summary.dat"
awk '
    { v[$1] = $2 }
    function check(name, ok, what) {
        printf "%-60s %s\n", what, ok ? "ok" : "FAILED"
        if (!ok) bad = 1
    }
    function abs(x) { return x < 0 ? -x : x }
    END {
        check("plateau", abs(v["plateau_bed"] / v["pJ"] - 1) <= 0.05,
              sprintf("bed plateau %.4g Pa vs pJ %.4g Pa (5 %%)", v["plateau_bed"], v["pJ"]))
        check("vol", v["volume_change_max_before_acoustic_time"] <= 1e-3,
              sprintf("water volume change before h0/c0 %.3g (0.1 %%)", v["volume_change_max_before_acoustic_time"]))
        check("mass", v["mass_change_max_before_acoustic_time"] <= 1e-3,
              sprintf("water mass change before h0/c0 %.3g (0.1 %%)", v["mass_change_max_before_acoustic_time"]))
        exit bad
    }' "$tmp/case/summary.dat"

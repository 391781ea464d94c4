#!/bin/bash
# The real Allrun on the coarse scene, read by compare: the bed probe holds a
# plateau within 5 % of the Joukowsky pressure over the tables' plateau window
# (0.1-0.9 h0/c0, mean of the probe), and the water volume and mass are
# conserved to 0.1 % up to h0/c0. Runs in a temporary folder.
set -eu
root=$1 here=$2
compare=${IMPACT_BUILD_DIR:?}/compare/compare
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$root/foam_case/Allrun" "$here/coarse.toml" --out "$tmp/case"
[ -f "$tmp/case/COMPLETE" ] || { echo "no COMPLETE marker"; exit 1; }
"$compare" report "$here/coarse.toml" --foam "$tmp/case" --out "$tmp/tables" --no-figures
pJ=$(awk -F, '$1 == "analytic" { print $5; exit }' "$tmp/tables/very_short.csv")
setting() { awk -v k="$1" '$1 == k { v = $2; sub(/;.*/, "", v); print v; exit }' "$tmp/case/system/caseSettings"; }
h0=$(setting h0) L=$(setting L) rho0=$(setting rho0) c0=$(setting c0)
ta=$(awk -v h="$h0" -v c="$c0" 'BEGIN { print h / c }')
fail=0
awk -F, -v pJ="$pJ" -v ta="$ta" '
    NR > 1 && $1 >= 0.1 * ta && $1 <= 0.9 * ta { s += $2; n++ }
    END { m = s / n / pJ; printf "bed plateau (mean over 0.1-0.9 h0/c0) %.4f p_J (5 %%)\n", m
          d = m - 1; if (d < 0) d = -d; exit !(n > 10 && d <= 0.05) }' "$tmp/tables/wall_pressure_foam.csv" || fail=1
# Against the initial layer, h0 L per width and rho0 h0 L.
awk -F, -v ta="$ta" -v v0="$(awk -v h="$h0" -v l="$L" 'BEGIN { printf "%.12g", h * l }')" -v rho0="$rho0" '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; m0 = rho0 * v0; next }
    $1 <= ta * (1 + 1e-9) {
        dv = $col["water_volume"] / v0 - 1; if (dv < 0) dv = -dv; if (dv > wv) wv = dv
        dm = $col["water_mass"] / m0 - 1; if (dm < 0) dm = -dm; if (dm > wm) wm = dm
    }
    END { printf "water volume change before h0/c0 %.3g, mass %.3g (0.1 %%)\n", wv, wm
          exit !(wv <= 1e-3 && wm <= 1e-3) }' "$tmp/tables/series_foam.csv" || fail=1
exit $fail

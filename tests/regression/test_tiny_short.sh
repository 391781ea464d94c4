#!/bin/bash
# The short term on the tiny scene: both real solvers with the cavitation
# floor to 5 ms, compare writes the tables, compare check holds them to
# tolerances-tiny-short.toml, and no SPH particle pair came closer than
# 0.5 d0 (particle shifting against clumping). Arguments: repository root,
# build folder.
set -eu
root=$1 build=$2
here="$root/tests/regression"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scene="$here/tiny-short.toml"
"$build/sph/sph" run "$scene" --out "$tmp/sph" --quiet > "$tmp/sph.txt"
IMPACT_BUILD_DIR="$build" "$root/foam_case/Allrun" "$scene" --out "$tmp/foam" > "$tmp/foam.log" 2>&1 \
    || { tail -n 20 "$tmp/foam.log"; exit 1; }
"$build/compare/compare" report "$scene" --sph "$tmp/sph/tiny-short.h5" --foam "$tmp/foam" --out "$tmp/t" --no-figures
sed -n '/## Run-up/,/^Run-up/p' "$tmp/t/tables.md"
"$build/compare/compare" check --tolerances "$here/tolerances-tiny-short.toml" "$tmp/t"
d0=$(awk '$1 == "d0" { print $3; exit }' "$scene")
awk -F, -v d0="$d0" 'NR == 1 { for (k = 1; k <= NF; ++k) if ($k == "pair_min") c = k; next }
    c && $c != "" && (m == "" || $c + 0 < m) { m = $c + 0 }
    END { if (!c) { print "series_sph.csv: no pair_min column"; exit 1 }
          printf "nearest SPH pair over the run: %.3f d0 (at least 0.5 d0)\n", m / d0; exit !(m >= 0.5 * d0) }' \
    "$tmp/t/series_sph.csv"

#!/bin/bash
# The long term on the tiny scene: both real solvers (SPH with the inflow
# buffer, interFoam with its inlet) to 1 s, compare writes the long-term
# tables and compare check holds them to tolerances-tiny-long.toml (the
# reflected bore against the shallow-water jump, the run-up of the two
# solvers). Arguments: repository root, build folder.
set -eu
root=$1 build=$2
here="$root/tests/regression"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scene="$here/tiny-long.toml"
"$build/sph/sph" run "$scene" --out "$tmp/sph" --quiet > "$tmp/sph.txt"
IMPACT_BUILD_DIR="$build" "$root/foam_case/Allrun" "$scene" --out "$tmp/foam" > "$tmp/foam.log" 2>&1 \
    || { tail -n 20 "$tmp/foam.log"; exit 1; }
"$build/compare/compare" report "$scene" --sph "$tmp/sph/tiny-long.h5" --foam "$tmp/foam" --out "$tmp/t" --no-figures
sed -n '/## Long term/,/theory |/p' "$tmp/t/tables.md"
"$build/compare/compare" check --tolerances "$here/tolerances-tiny-long.toml" "$tmp/t"

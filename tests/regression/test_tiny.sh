#!/bin/bash
# Solver agreement on the tiny scene: the real SPH and OpenFOAM binaries run
# it, compare writes the tables and figures, and compare check holds them to
# tolerances-tiny.toml. Arguments: repository root, build folder.
set -eu
root=$1 build=$2
here="$root/tests/regression"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scene="$here/tiny.toml"
OMP_NUM_THREADS=1 "$build/sph/sph" run "$scene" --out "$tmp/sph" --quiet > "$tmp/sph.txt"
IMPACT_BUILD_DIR="$build" "$root/foam_case/Allrun" "$scene" --out "$tmp/foam" > "$tmp/foam.log" 2>&1 \
    || { tail -n 20 "$tmp/foam.log"; exit 1; }
"$build/compare/compare" report "$scene" --sph "$tmp/sph/tiny.h5" --foam "$tmp/foam" --out "$tmp/tiny"
cat "$tmp/tiny/very_short.csv" "$tmp/tiny/wall_agreement.csv"
"$build/compare/compare" check --tolerances "$here/tolerances-tiny.toml" "$tmp/tiny"

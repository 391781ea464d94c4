#!/bin/bash
# ./Allrun --study --quick in a temporary folder: the study's tables and
# figures exist with their columns; every run that did not finish names the
# check that stopped it; the convergence series gives an order; the runs
# share the cores (each on one, two at once here); a second call keeps every
# run. Arguments: repository root, build folder, and the
# results folder (kept for regression_study_slurm, which compares with it).
set -eu
root=$1 build=$2 keep=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rm -rf "$keep"
IMPACT_BUILD_DIR="$build" "$root/Allrun" --study --quick --out "$keep" > "$tmp/study.log" 2>&1 \
    || { tail -n 30 "$tmp/study.log"; exit 1; }
s="$keep/study"
fail() { echo "FAIL: $*"; exit 1; }
header() { [ "$(head -n 1 "$1")" = "$2" ] || fail "$1: header '$(head -n 1 "$1")', expected '$2'"; }
header "$s/trade.csv" "solver,scene,knob,value,ct_s,metric,error,status"
header "$s/convergence.csv" "solver,metric,order,r2,group,knob,resolutions,richardson_order"
header "$s/cost.csv" "solver,switched,ct_s,ct_saved_s,ct_saved_pct,metric,error,baseline_error,status"
header "$s/stability.csv" "solver,knob,value,outcome,detail"
for png in pareto stability; do
    [ "$(head -c 8 "$s/$png.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$png.png is not a PNG"
done
# Both solvers measured against a reference, every metric with a number
for solver in sph foam; do
    n=$(awk -F, -v s="$solver" '$1 == s && $7 != "" { n++ } END { print n + 0 }' "$s/trade.csv")
    [ "$n" -ge 3 ] || fail "trade.csv: $n measured rows for $solver"
done
# The SPH d0 series gives an order for the bed plateau
awk -F, '$1 == "sph" && $2 == "bed_plateau" && $3 != "" { f = 1 } END { exit !f }' "$s/convergence.csv" \
    || fail "convergence.csv: no SPH order for bed_plateau"
# No run hung; a failed run says which check fired and at what ST
! grep -q ",hung," "$s/stability.csv" || fail "a run hung"
awk -F, '$4 == "failed" { n++; if ($0 !~ /ST [0-9.e-]+ s/) bad = 1 } END { exit !(n >= 1 && !bad) }' "$s/stability.csv" \
    || fail "stability.csv: no failed run, or one without the check and ST"
grep -q "^## Cheapest setting per accuracy level" "$s/study.md" || fail "study.md has no Pareto table"
# Each run takes one core, so on a machine of two or more a run starts while another runs
if [ "$(nproc)" -ge 2 ]; then
    awk '/ started$/ { if (++busy > most) most = busy } /: (ok|failed|refused|hung) in / { busy-- } END { exit !(most >= 2) }' \
        "$tmp/study.log" || fail "no two runs at once on $(nproc) cores"
fi
# Resumed: a second call makes no run
IMPACT_BUILD_DIR="$build" "$build/bench/study" --plan "$root/bench/study.toml" --out "$s" --quick > "$tmp/again.log" 2>&1 \
    || { tail -n 20 "$tmp/again.log"; exit 1; }
grep -q "study: 0 runs made" "$tmp/again.log" || fail "the second call ran again: $(grep 'runs made' "$tmp/again.log")"
# The budget: with 1 s, the runs not yet made are listed as skipped and none is made
"$build/bench/study" --plan "$root/bench/study.toml" --out "$tmp/empty" --quick --budget 1 --dry-run > "$tmp/budget.log" 2>&1 \
    || { cat "$tmp/budget.log"; exit 1; }
grep -q "skipped (over budget)" "$tmp/budget.log" || fail "a 1 s budget skips nothing: $(tail -n 3 "$tmp/budget.log")"
tail -n 3 "$tmp/study.log"
echo "study quick: $(grep -c . "$s/trade.csv") trade rows, $(awk -F, '$4 == "failed"' "$s/stability.csv" | wc -l) failed stability runs"

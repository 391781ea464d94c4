#!/bin/bash
# ./Allrun --study --quick --launcher slurm on a one-node Slurm started here
# (slurm_local.sh, stopped at the end): every run goes through sbatch and
# the study's tables are those of the local runner (the study_quick
# fixture's folder) but for the computing times. Arguments: repository root,
# build folder, the local study's results folder.
set -eu
root=$1 build=$2 local=$3
tmp=$(mktemp -d)
here=$(dirname "${BASH_SOURCE[0]}")
cleanup() {  # keeps the test's own exit status
    local rc=$?
    bash "$here/slurm_local.sh" --stop "$tmp/slurm"
    rm -rf "$tmp" 2> /dev/null || { sleep 1; rm -rf "$tmp" || true; }
    exit $rc
}
trap cleanup EXIT
conf=$(bash "$here/slurm_local.sh" "$tmp/slurm") || exit $?
export SLURM_CONF=$conf
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$local/study/trade.csv" ] || fail "no local study in $local (the study_quick fixture)"
IMPACT_BUILD_DIR="$build" "$root/Allrun" --study --quick --launcher slurm --out "$tmp/r" > "$tmp/study.log" 2>&1 \
    || { tail -n 30 "$tmp/study.log"; exit 1; }
s="$tmp/r/study"
# every run was a Slurm job
n_runs=$(find "$s/runs" -name outcome.txt | wc -l)
n_jobs=$(find "$s/runs" -name '*.sbatch' | wc -l)
[ "$n_runs" -gt 0 ] && [ "$n_runs" -eq "$n_jobs" ] || fail "$n_runs runs, $n_jobs sbatch jobs"
# The tables without their CT columns (and those derived from CT) match the local runner's.
strip() {  # FILE DIR: the CSV without the columns whose name starts with ct_, the CT in a run's detail, nor DIR
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = ($i !~ /^ct_/) } { o = ""; for (i = 1; i <= NF; i++) if (!(i in keep) || keep[i]) o = o (o == "" ? "" : ",") $i; print o }' "$1" \
        | sed -E 's/; CT [^"]*"/"/' | sed "s|$2||g"
}
for t in trade convergence stability; do
    diff <(strip "$local/study/$t.csv" "$local") <(strip "$s/$t.csv" "$tmp/r") > "$tmp/$t.diff" \
        || { head -n 20 "$tmp/$t.diff"; fail "$t.csv differs from the local runner's"; }
done
# cost.csv is the CT a switch saves: its error columns must match
cut_cost() { awk -F, '{ print $1 "," $2 "," $6 "," $7 "," $8 "," $9 }' "$1"; }
diff <(cut_cost "$local/study/cost.csv") <(cut_cost "$s/cost.csv") > "$tmp/cost.diff" \
    || { head -n 20 "$tmp/cost.diff"; fail "cost.csv's errors differ from the local runner's"; }
echo "study quick through Slurm: $n_jobs jobs, trade, convergence, stability and cost errors as the local runner's"

#!/bin/bash
# Real OpenFOAM runs of the coarse scene for the reader tests, made in WORK:
#   serial/   Allrun --end 2e-4
#   restart/  Allrun --end 1e-4, then the case continued from its latest time
#             T to the end time of serial/ (postProcessing then holds the
#             start-time folders 0/ and T/), then that continuation run once
#             more from T (the function objects then write NAME_T files next
#             to the first continuation's NAME files in T/; the probes
#             overwrite theirs)
#   np2/      Allrun --np 2 --end 2e-4
# Each has one snapshot before and one after the restart time.
# usage: make_foam_runs.sh ROOT SCENE WORK   (IMPACT_BUILD_DIR for foam-settings)
set -eu
root=$1 scene=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
allrun() { "$root/foam_case/Allrun" "$scene" --set 'run.snapshot_times=[5e-5, 1.5e-4]' "$@"; }

allrun --out "$work/serial" --end 2e-4
allrun --np 2 --out "$work/np2" --end 2e-4
allrun --out "$work/restart" --end 1e-4

# The continuation: the straight run's settings (endTime, nSteps and
# snapshots of 2e-4), from the latest time written
cd "$work/restart"
first_ct=$(awk '$1 == "CT" { print $2 }' COMPLETE)
rm COMPLETE
cp ../serial/system/caseSettings system/caseSettings
sed -i 's/^startFrom .*/startFrom       latestTime;/' system/controlDict
grep -q '^startFrom       latestTime;' system/controlDict
set +u
. /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true  # its status means nothing
set -u
# The application Allrun ran (the suite's solver where it was built)
app=$(foamDictionary -entry application -value system/controlDict)
bin=$app
[ -x "${IMPACT_BUILD_DIR:-}/foam_case/solvers/$app" ] && bin=$IMPACT_BUILD_DIR/foam_case/solvers/$app
solve() {
    "$bin" > "log.$app.$1" 2>&1 || { tail -n 25 "log.$app.$1"; exit 1; }
}
start=$(date +%s.%N)
solve restart
end=$(date +%s.%N)

# The same continuation again, from the restart time T
T=$(ls -d postProcessing/wallProbes/0.* | head -n 1)
T=${T##*/}
sed -i "s/^startFrom .*/startFrom       startTime;/; s/^startTime .*/startTime       $T;/" system/controlDict
grep -q "^startTime       $T;" system/controlDict
solve rerun

# CT of the first run and its continuation
ct=$(awk -v a="$start" -v b="$end" -v c="$first_ct" 'BEGIN { printf "%.2f", c + b - a }')
printf 'CT %s s\nranks 1\n' "$ct" > COMPLETE
ls postProcessing/wallProbes/* postProcessing/pressureMinMax/*

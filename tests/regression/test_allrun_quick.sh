#!/bin/bash
# ./Allrun --quick in a temporary folder: every stage passes, and the report,
# the tables and the figures exist and parse. Arguments: repository root,
# build folder.
set -eu
root=$1 build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
IMPACT_BUILD_DIR="$build" "$root/Allrun" --quick --out "$tmp/results" > "$tmp/allrun.log" 2>&1 \
    || { tail -n 30 "$tmp/allrun.log"; exit 1; }
tail -n 6 "$tmp/allrun.log"
r="$tmp/results"
fail() { echo "FAIL: $*"; exit 1; }
grep -q "^## Very short term" "$r/REPORT.md" || fail "REPORT.md has no very-short section"
header() { [ "$(head -n 1 "$1")" = "$2" ] || fail "$1: header '$(head -n 1 "$1")', expected '$2'"; }
pngs() {  # DIR NAME...: each DIR/figures/NAME.png a PNG with something drawn
    local d=$1 png f; shift
    for png in "$@"; do
        f="$d/figures/$png.png"
        [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$f is not a PNG"
        [ "$(stat -c %s "$f")" -gt 10000 ] || fail "$f is nearly empty"
    done
}
for scene in impact-c1400 impact-c700; do
    d="$r/$scene"
    header "$d/very_short.csv" "solver,c0,st,peak_pa,pj_pa,rel_err,ct_s"
    header "$d/wall_agreement.csv" "c0,pair,window,rms_rel,peak_rel"
    header "$d/short_term.csv" "solver,c0,st,peak_pa,peak_abs_pa,y_m,mean_pa,repro_rel,ct_s,status"
    header "$d/runup.csv" "t,sph_m,foam_m,sph_thick_m,foam_thick_m"
    header "$d/cavitation.csv" "t,sph_m2,foam_m2"
    # Both solvers reach the short term: a peak, a mean and a repro_rel at each ST
    for s in sph foam; do
        n=$(awk -F, -v s="$s" '$1 == s && $4 != "" && $7 != "" && $8 != "" { n++ } END { print n + 0 }' "$d/short_term.csv")
        [ "$n" -eq 2 ] || fail "$d/short_term.csv: $n complete short-term rows for $s, expected 2"
    done
    # Run-up at the end for both solvers, above the still-water level
    tail -n 1 "$d/runup.csv" | awk -F, '{ exit !($2 > 0.5 && $3 > 0.5) }' || fail "$d/runup.csv: no run-up above h0 at the end"
    # and of water two cells thick, no higher than OpenFOAM's wet point
    tail -n 1 "$d/runup.csv" | awk -F, '{ exit !($4 > 0.5 && $5 > 0.5 && $5 <= $3) }' \
        || fail "$d/runup.csv: no two-thick run-up above h0 at the end, or one above the wet point"
    [ ! -e "$d/long_term.csv" ] || fail "$d/long_term.csv: an acoustic scene has no long-term table"
    for s in sph foam acoustic; do
        head -n 1 "$d/wall_pressure_$s.csv" | grep -q '^t,y=' || fail "$d/wall_pressure_$s.csv: no t,y=... header"
    done
    # Both solvers have a row at each very-short ST, every field a number where one is due
    for s in sph foam; do
        n=$(awk -F, -v s="$s" '$1 == s && $4 + 0 > 0 && $5 + 0 > 0 && $6 != "" { n++ } END { print n + 0 }' "$d/very_short.csv")
        [ "$n" -ge 2 ] || fail "$d/very_short.csv: $n complete rows for $s"
    done
    pngs "$d" wall_pressure field_peak field_0.0003 field_0.0005 field_0.009 field_0.01 short_term
done
# The long-term scenes (to 0.5 s with --quick): one row per solver, the
# energy budget, the gauges and the run-up, and their figures.
grep -q "^## Long term" "$r/REPORT.md" || fail "REPORT.md has no long-term section"
for scene in long-fr0.1 long-fr2.86; do
    d="$r/$scene"
    header "$d/long_term.csv" "solver,fr,regime,runup_m,runup_t_s,h1_m,h1_theory_m,bore_speed_mps,bore_speed_theory_mps,wall_force_npm,ref_force_npm,ct_s,status"
    for s in sph foam; do
        n=$(awk -F, -v s="$s" '$1 == s && $4 + 0 > 0 && $10 + 0 > 0 { n++ } END { print n + 0 }' "$d/long_term.csv")
        [ "$n" -eq 1 ] || fail "$d/long_term.csv: no run-up and wall force for $s"
    done
    header "$d/energy.csv" "t,kinetic,potential,elastic,inflow,removed,dissipated"
    header "$d/runup.csv" "t,sph_m,foam_m,sph_thick_m,foam_thick_m"
    head -n 1 "$d/gauges.csv" | grep -q '^solver,t,x=' || fail "$d/gauges.csv: no solver,t,x=... header"
    [ ! -e "$d/very_short.csv" ] || fail "$d/very_short.csv: a long-term scene has no acoustic tables"
    pngs "$d" long_term energy flow_0.5
done
# The dam breaks (with --quick a tenth of the column across, to half their
# end time): dam_break.csv with values of both solvers against the
# experiment, and the figures against it.
grep -q "^## Against experiment" "$r/REPORT.md" || fail "REPORT.md has no section against experiment"
for scene in dambreak-martin-moyce dambreak-lobovsky; do
    d="$r/$scene"
    header "$d/dam_break.csv" "solver,metric,z_or_x,measured,experiment,rel_err,status"
    header "$d/long_term.csv" "solver,fr,regime,runup_m,runup_t_s,h1_m,h1_theory_m,bore_speed_mps,bore_speed_theory_mps,wall_force_npm,ref_force_npm,ct_s,status"
    # every row has the experiment's value; a missing measured value says why
    awk -F, 'NR > 1 && ($5 == "" || ($4 == "" && $7 ~ /^"(ok|off|reported)/)) { bad = 1; print } END { exit bad }' \
        "$d/dam_break.csv" || fail "$d/dam_break.csv: a row without the experiment's value or without a reason"
done
for s in sph foam; do
    n=$(awk -F, -v s="$s" '$1 == s && $4 != "" { n++ } END { print n + 0 }' "$r/dambreak-martin-moyce/dam_break.csv")
    [ "$n" -ge 3 ] || fail "dambreak-martin-moyce/dam_break.csv: $n measured values for $s, expected the front and the residual height"
done
pngs "$r/dambreak-martin-moyce" front residual_height
pngs "$r/dambreak-lobovsky" sensors
echo "Allrun --quick: report, tables and figures present"

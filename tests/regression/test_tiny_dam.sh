#!/bin/bash
# A tiny dam break through both real solvers: the tank geometry ([geometry]
# back = "wall", column < L), Martin & Moyce's column (n^2 = 2) let go at
# rest. Tolerances written before the first run:
# - mass: the SPH keeps every particle (none removed); OpenFOAM's water
#   volume stays within 0.5 % of a H.
# - no solver's surge front (the depth first above H / 10 at a gauge) reaches
#   a gauge before Ritter's dry-bed front x = a + 2 sqrt(g H) t, the
#   shallow-water upper bound.
# - OpenFOAM's front speed between the gauges (Z = x / a = 3 and 4) within
#   15 % of Martin & Moyce's (1952, Table 2, n^2 = 2, a = 2.25 in: Z = 3.00
#   at T = 2.51, 4.11 at T = 3.33 with T = t sqrt(2 g / a), so dZ/dT = 1.35);
#   a time difference is free of the experiment's uncertain time origin; 15 %
#   because the front's tip is two cells deep at 10 cells across the column.
# - the SPH front (the long-time scheme: the Riemann wall, eta = 3 with the
#   continuity equation's Riemann dissipation) at both gauges within 10 % of
#   Martin & Moyce's T (2.51 at Z = 3, 3.22 at Z = 4 interpolated), and the
#   SPH energy lost by the time the front reaches Z = 4 below 10 % of the
#   column's potential energy above the bed: before the front meets the far
#   wall the collapse is nearly inviscid (the old long-time scheme lost 78 %
#   by 0.5 s and reached Z = 3 70 % late).
# Arguments: repository root, build folder.
set -eu
root=$1 build=$2
here="$root/tests/regression"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scene="$here/tiny-dam.toml"
"$build/sph/sph" run "$scene" --out "$tmp/sph" --quiet > "$tmp/sph.txt"
IMPACT_BUILD_DIR="$build" "$root/foam_case/Allrun" "$scene" --out "$tmp/foam" > "$tmp/foam.log" 2>&1 \
    || { tail -n 20 "$tmp/foam.log"; exit 1; }
"$build/compare/compare" report "$scene" --sph "$tmp/sph/tiny-dam.h5" --foam "$tmp/foam" --out "$tmp/t" --no-figures
grep -E '^\| (SPH|OpenFOAM) ' "$tmp/t/tables.md" | head -2
fail=0
removed=$(awk '$1 == "particles" { print $6 }' "$tmp/sph.txt")
echo "SPH particles removed: $removed (allowed 0)"
[ "$removed" = 0 ] || fail=1
awk -F, 'NR == 1 { for (k = 1; k <= NF; ++k) c[$k] = k; next }
         { v = $c["water_volume"] } NR == 2 { v0 = $c["water_volume"] }
         END { d = (v - v0) / v0; printf "OpenFOAM water volume: %+.4f %% (allowed 0.5 %%)\n", 100 * d
               exit (d > 0.005 || d < -0.005) }' "$tmp/t/series_foam.csv" || fail=1
# a = 0.05 m, H = 0.1 m, g = 9.81 m/s2 (tiny-dam.toml)
awk -F, -v a=0.05 -v H=0.1 -v g=9.81 '
  NR == 1 { n = NF; for (k = 3; k <= NF; ++k) { x[k] = substr($k, 3) + 0 }; next }
  { for (k = 3; k <= n; ++k) if (!(($1, k) in t) && $k + 0 > 0.1 * H) t[$1, k] = $2 }
  END {
    bad = 0
    split("sph foam", S, " ")
    for (i = 1; i <= 2; ++i)
      for (k = 3; k <= n; ++k) {
        ritter = (x[k] - a) / (2 * sqrt(g * H))
        if (!((S[i], k) in t)) { printf "%s: the front never reached x = %g m\n", S[i], x[k]; bad = 1; continue }
        printf "%s: front at x = %g m at %.3f s (Ritter %.3f s)\n", S[i], x[k], t[S[i], k], ritter
        if (t[S[i], k] < ritter) { print "  faster than the shallow-water bound"; bad = 1 }
      }
    split("2.51 3.22", mm, " ")
    for (k = 3; k <= n; ++k) if (("sph", k) in t) {
      T = t["sph", k] * sqrt(2 * g / a)
      printf "SPH front at Z = %g: T = %.3f against Martin & Moyce %.2f (%+.1f %%, allowed 10 %%)\n", x[k] / a, T, mm[k - 2], 100 * (T / mm[k - 2] - 1)
      if (T < 0.9 * mm[k - 2] || T > 1.1 * mm[k - 2]) bad = 1
    }
    if (("foam", 3) in t && ("foam", 4) in t) {
      dZdT = ((x[4] - x[3]) / a) / ((t["foam", 4] - t["foam", 3]) * sqrt(2 * g / a))
      printf "OpenFOAM front speed dZ/dT %.3f against Martin & Moyce 1.35 (allowed 15 %%)\n", dZdT
      if (dZdT < 0.85 * 1.35 || dZdT > 1.15 * 1.35) bad = 1
    }
    exit bad
  }' "$tmp/t/gauges.csv" || fail=1
# The SPH energy budget (energy.csv: t,kinetic,potential,elastic,...) when the
# front passes Z = 4
t4=$(awk -F, -v H=0.1 'NR == 1 { next } $1 == "sph" && $4 + 0 > 0.1 * H { print $2; exit }' "$tmp/t/gauges.csv")
awk -F, -v t4="$t4" -v rho=1000 -v g=9.81 -v a=0.05 -v H=0.1 '
  NR == 1 { next }
  NR == 2 { e0 = $2 + $3 + $4 }
  $1 + 0 <= t4 + 0 { e = $2 + $3 + $4 }
  END { pe = rho * g * a * H * H / 2; lost = (e0 - e) / pe
        printf "SPH energy lost by t = %s s (front at Z = 4): %.2f %% of rho g a H^2 / 2 (allowed 10 %%)\n", t4, 100 * lost
        exit (t4 == "" || lost > 0.10) }' "$tmp/t/energy.csv" || fail=1
exit $fail

/// \file markdown.cpp
/// \brief tables.md: every table of a scene in Markdown, with the scene,
///        resolution and solver settings it came from.
#include "impact/compare/columns.hpp"
#include "impact/compare/solvers.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/format.hpp"
#include "markdown.hpp"
#include "text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "impact/compare/paper.hpp"
#include "impact/compare/reference.hpp"

namespace impact::compare {

using namespace text;
using columns::cell::g4;  // four significant digits, "-" for no value: the tables' cells


std::string markdown(const Inputs& in, const Tables& T) {
  const scene::Scene& s = in.scene;
  const double pJ = s.p_J();
  const auto shock = tait_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0, s.fluid.gamma);
  const auto linear = linear_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0);
  std::ostringstream o;
  o << "# " << s.name << ": tables\n\n";
  o << "Scene file `" << in.scene_file << "`: h0 = " << num(s.geometry.h0) << " m, v0 = "
    << num(s.geometry.v0) << " m/s, L = " << num(s.geometry.L) << " m, c0 = " << num(s.fluid.c0)
    << " m/s, rho0 = " << num(s.fluid.rho0) << " kg/m3; p_J = rho0 c0 v0 = " << mpa(pJ)
    << " MPa. The jump that stops each solver's fluid (Rankine-Hugoniot): " << mpa(shock.p) << " MPa ("
    << pct(shock.p / pJ - 1.) << ") for SPH's Tait water, " << mpa(linear.p) << " MPa (" << pct(linear.p / pJ - 1.)
    << ") for OpenFOAM's linear perfectFluid. Pressures are gauge.\n\n";
  for (const Record* r : in.runs())
    o << "- " << long_name(r->solver) << ": " << r->settings << "; CT " << seconds(r->ct_s)
      << " s, " << r->steps << " steps; `" << r->source << "`\n";
  for (const Record* r : in.runs())
    for (const auto& w : r->warnings) o << "- **warning**: " << w << "\n";
  if (in.runs().empty()) o << "- no solver run given: references only\n";
  for (const Record* r : in.runs()) {
    if (r->pair_min.size() == r->t.size() && !r->t.empty()) {
      const auto it = std::min_element(r->pair_min.begin(), r->pair_min.end());
      o << "- " << long_name(r->solver) << " nearest particle pair over the run: " << str("{:.3f}", *it / s.sph.d0)
        << " d0 at t = " << str("{:.4g}", r->t[static_cast<std::size_t>(it - r->pair_min.begin())]) << " s\n";
    }
    if (r->e_kinetic.size() == r->t.size() && r->t.size() > 1) {
      auto E = [&](std::size_t i) { return r->e_kinetic[i] + r->e_potential[i] + r->e_elastic[i]; };
      const std::size_t n = r->t.size() - 1;
      o << "- " << long_name(r->solver) << " energy budget: kinetic + potential + elastic "
        << str("{:.6g}", E(0)) << " J/m at t = 0, " << str("{:.6g}", E(n)) << " J/m at " << str("{:.3g}", r->t[n])
        << " s (" << pct(E(n) / E(0) - 1.) << "; elastic " << str("{:.4g}", r->e_elastic[n]) << " J/m)\n";
    }
    if (r->water_volume.size() == r->t.size() && !r->t.empty()) {
      const double v0 = s.geometry.h0 * s.geometry.water_length();
      o << "- " << long_name(r->solver) << " water volume: " << str("{:+.4f} %", 100. * (r->water_volume.back() / v0 - 1.))
        << " of h0 column at " << str("{:.3g}", r->t.back()) << " s (it grows where the water is in tension: "
        << "cavitated water, or water created at pMin by a solver that clips there)\n";
    }
    if (r->water_mass.size() == r->t.size() && r->t.size() > 1)
      o << "- " << long_name(r->solver) << " water mass: " << str("{:+.4f} %", 100. * (r->water_mass.back() / r->water_mass.front() - 1.))
        << " from the first sample to " << str("{:.3g}", r->t.back()) << " s\n";
  }
  o << "\n## Very short term: peak of the pressure field p_p [MPa] (error against p_J)\n\n";
  std::vector<std::string> solvers;
  for (const auto& r : T.very_short)
    if (std::find(solvers.begin(), solvers.end(), r.solver) == solvers.end()) solvers.push_back(r.solver);
  o << "| c0 [m/s] | ST [s] |";
  for (const auto& n : solvers) o << " " << long_name(n) << " |";
  o << "\n|---|---|";
  for (std::size_t i = 0; i < solvers.size(); ++i) o << "---|";
  o << "\n";
  for (double st : very_short_times(s)) {
    o << "| " << num(s.fluid.c0) << " | " << str("{:.1e}", st) << " |";
    for (const auto& n : solvers) {
      auto it = std::find_if(T.very_short.begin(), T.very_short.end(),
                             [&](const VeryShortRow& r) { return r.solver == n && r.st == st; });
      if (it == T.very_short.end()) o << " - |";
      else if (n == "analytic") o << " " << mpa(it->peak_pa) << " |";
      else o << " " << mpa(it->peak_pa) << " (" << pct(it->rel_err) << "), CT " << seconds(it->ct_s) << " s |";
    }
    o << "\n";
  }
  o << "\nCT: computing time from the start of the run to that ST (OpenFOAM: the solver's "
       "ExecutionTime; the paper: its Figs. 2-3).";
  o << "\n\n";

  o << "## Wall pressure at the bed probe (y = " << num(s.probes.heights.front())
    << " m): difference over windows, in % of p_J\n\n"
       "| pair | window | t [ms] | RMS | peak | samples |\n|---|---|---|---|---|---|\n";
  for (const auto& r : T.wall_agreement)
    o << "| " << r.pair << " | " << r.window << " | " << str("{:.3f}", 1e3 * r.t0) << " - "
      << str("{:.3f}", 1e3 * r.t1) << " | " << str("{:.2f}", 100. * r.rms_rel) << " | "
      << str("{:.2f}", 100. * r.peak_rel) << " | " << r.samples << " |\n";
  o << "\nplateau: 0.1-0.9 h0/c0 (the bed holds p_J); relief: 1.05-1.4 h0/c0 (the surface "
       "rarefaction arrives); all: from impact to min(1 ms, 2 L/c0, end of run).\n\n";

  if (!T.impulse.empty()) {
    o << "## Wall pressure impulse [Pa s] (hydrostatic part removed)\n\n"
         "| y [m] | window [ms] | Cooker-Peregrine P(y) | acoustic series | SPH | OpenFOAM |\n|---|---|---|---|---|---|\n";
    auto pas = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? str("{:.1f}", *v) : "-"; };
    for (const auto& r : T.impulse)
      o << "| " << (std::isfinite(r.y) ? num(r.y) : "whole wall [N s/m]") << " | " << str("{:.3g}", 1e3 * r.window_s)
        << " | " << pas(r.cooker_peregrine) << " | " << pas(r.acoustic) << " | " << pas(r.sph) << " | "
        << pas(r.foam) << " |\n";
    o << "\nP(y) is the limit of the acoustic impulse for long times; over a window of a few h0/c0 "
         "the acoustic column shows how far that limit is (the series holds to 2 L/c0 only). With "
         "cavitation the impulse over the short term need not equal P(y).\n\n";
  }

  o << "## Short term: peak wall pressure within h0/4 of the still-water level\n\n"
    << columns::markdown(columns::short_term, T.short_term);
  o << "\nAbsolute = gauge + [fluid] p_atm = " << num(s.fluid.p_atm) << " Pa. "
    << (s.physics.pressure_floor ? "Cavitation floor on: no water pressure below p_vapour - p_atm = " +
                                       num(s.fluid.p_vapour - s.fluid.p_atm) + " Pa gauge.\n\n"
                                 : std::string("No cavitation floor.\n\n"));
  const auto& S = T.short_series;
  if (!S.t.empty()) {
    auto last_and_peak = [&](const std::vector<double>& f) {
      double last = kNaN, peak = kNaN, t_peak = kNaN;
      for (std::size_t i = 0; i < f.size(); ++i)
        if (std::isfinite(f[i])) {
          last = f[i];
          if (!(f[i] <= peak)) { peak = f[i]; t_peak = S.t[i]; }
        }
      return std::array<double, 3>{last, peak, t_peak};
    };
    o << "## Run-up and cavitation (runup.csv, cavitation.csv)\n\n"
         "| solver | run-up at the end [m] | highest run-up [m] | two thick at the end [m] | highest two thick [m] | "
         "largest area at the floor [m2/m] | at t [s] |\n"
         "|---|---|---|---|---|---|---|\n";
    for (const auto& [name, ru, rt, ar] : {std::tuple{"SPH", &S.sph_runup, &S.sph_runup_thick, &S.sph_area},
                                           std::tuple{"OpenFOAM", &S.foam_runup, &S.foam_runup_thick, &S.foam_area}}) {
      const auto a = last_and_peak(*ru), th = last_and_peak(*rt), b = last_and_peak(*ar);
      if (!std::isfinite(a[0]) && !std::isfinite(b[0])) continue;
      o << "| " << name << " | " << g4(a[0]) << " | " << g4(a[1]) << " | " << g4(th[0]) << " | " << g4(th[1]) << " | "
        << g4(b[1]) << " | " << g4(b[2]) << " |\n";
    }
    o << "\nRun-up: the highest wet point on the wall face (SPH: fluid within d0 of it; OpenFOAM: "
         "alpha.water >= 0.5 in the wall's column of cells). Two thick: the top of the highest water that is at "
         "least two particle spacings (SPH: fluid within d0 of the wall and in the next d0, in one row d0 high) "
         "or two cells (OpenFOAM: alpha.water >= 0.5 in the wall's cell and the next one out) thick, so a film "
         "of one particle or one cell does not count. Area at the floor: water at p <= p_vapour - p_atm.\n\n";
  }

  return o.str();
}


namespace {

/// The dam break against its experiment (dam_break.csv): the rows, how
/// each is measured, and the data's sources.
std::string experiment_markdown(const Inputs& in, const Tables& T) {
  const scene::Scene& s = in.scene;
  std::ostringstream o;
  auto pc = [](double f) { return str("{:g} %", 100. * f); };
  o << "## Against experiment (dam_break.csv)\n\n";
  if (!in.experiment) {
    o << "No experiment data was read (compare report --data DIR).\n";
    return o.str();
  }
  o << columns::markdown(columns::dam_break, T.dam_break) << "\n";
  if (s.experiment.name == scene::ExperimentName::martin_moyce)
    o << "Martin & Moyce (1952), the column n^2 = 2 (a wide, H = 2a high). front_T: T = t sqrt(g H) / a (t sqrt(2 g / "
         "a) for H = 2a) when the depth at the gauge x = Z a first exceeds "
      << pc(kFrontLevel) << " of H, against Table 2's T at that Z (linear between its rows); ok within "
      << pc(kFrontTol) << ". residual_height: h / H at the gauge nearest the back wall at tau = t sqrt(g / a), "
         "against Table 6; ok within "
      << pc(kResidualTol)
      << ". The table's time origin is its own: each run was shifted so that T = 1.19 at Z = 1.44, the gate's "
         "opening taking a while; front_T_origin sets the run's origin the same way (its T at Z = 1.44 made "
         "1.19), front_T keeps t = 0 at the release. Figures: "
         "front.png (with Koshizuka & Oka's front, a column L x 2L), residual_height.png.\n\n";
  else
    o << "Lobovsky et al. (2014), H = 0.3 m: the far-wall pressure p / (rho0 g H) against t sqrt(g / H) at the "
         "sensors' heights (y [m]; a dry probe reads 0). peak_p: the largest pressure within "
      << str("{:g}", kImpactSpan) << " of the first time it reaches " << str("{:g}", kImpactLevel)
      << " (the first peak), peak_t: when; mean_3_5: the time mean over " << str("{:g}", kMeanFrom)
      << " <= t sqrt(g / H) <= " << str("{:g}", kMeanTo)
      << ". Sensor 2 (0.015 m) is held to the experiment's 2.5-97.5 % band over its repeated runs (the band's "
         "first peaks, the band's means), its peak time to the median's within "
      << pc(kPeakTimeTol)
      << "; sensors 1, 3 and 4 are digitised single curves: reported. Figure: sensors.png.\n\n";
  o << "Data (data/, line 1 of each file):\n\n";
  for (const auto& f : in.experiment->files) o << "- " << f << "\n";
  o << "\n";
  return o.str();
}

}  // namespace

std::string long_term_markdown(const Inputs& in, const Tables& T) {
  const scene::Scene& s = in.scene;
  const auto& G = s.geometry;
  std::ostringstream o;
  o << "# " << s.name << ": tables\n\n";
  const bool tank = G.tank();
  o << "Scene file `" << in.scene_file << "`: ";
  if (tank)
    o << "a tank 0 <= x <= " << num(G.L) << " m, the water column " << num(G.water_length()) << " m long and " << num(G.h0)
      << " m deep at v0 = " << num(G.v0) << " m/s collapsing against the wall at x = L";
  else
    o << "inflow of h0 = " << num(G.h0) << " m at v0 = " << num(G.v0) << " m/s (Fr = " << str("{:.3g}", s.froude())
      << ") from x = 0 against the wall at x = L = " << num(G.L) << " m";
  o << ", to " << num(s.run.end_time) << " s; incompressible flow (OpenFOAM interFoam; SPH with the artificial "
    << "sound speed c0 = " << num(s.fluid.c0) << " m/s).\n\n";
  for (const Record* r : in.runs())
    o << "- " << long_name(r->solver) << ": " << r->settings << "; CT " << seconds(r->ct_s) << " s, " << r->steps
      << " steps; `" << r->source << "`\n";
  for (const Record* r : in.runs())
    for (const auto& w : r->warnings) o << "- **warning** (" << long_name(r->solver) << "): " << w << "\n";
  for (const Record* r : in.runs()) {
    if (r->mach.size() == r->t.size() && !r->t.empty()) {
      const double m = *std::max_element(r->mach.begin(), r->mach.end());
      const double d = *std::max_element(r->drho_max.begin(), r->drho_max.end());
      o << "- " << long_name(r->solver) << " compressibility: largest Mach number " << str("{:.3f}", m)
        << ", largest |rho/rho0 - 1| " << str("{:.2f} %", 100. * d) << "\n";
    }
    if (r->water_volume.size() == r->t.size() && !r->t.empty()) {
      const double expected = G.h0 * G.water_length() + (s.physics.inflow ? G.h0 * G.v0 * r->t.back() : 0.);
      o << "- " << long_name(r->solver) << " water volume at " << str("{:.3g}", r->t.back()) << " s: "
        << str("{:.5g}", r->water_volume.back()) << " m2/m against h0 (column + v0 t) = " << str("{:.5g}", expected) << " ("
        << pct(r->water_volume.back() / expected - 1.) << ")\n";
    }
  }
  const Bore b = tank ? Bore{} : reflected_bore(G.h0, G.v0, s.fluid.g, s.fluid.rho0);
  o << "\n## Long term: the jet or the reflected bore (long_term.csv)\n\n"
       "| solver | regime | largest run-up [m] | at [s] | h1 at x = " << (s.probes.gauges.empty() ? kNaN : s.probes.gauges[0])
    << " m [m] | h1 further up [m] | bore speed [m/s] | wall force at the end [N/m] | CT [s] | status |\n"
       "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : T.long_term)
    o << "| " << long_name(r.solver) << " | " << r.regime << " | " << g4(r.runup_m) << " | " << g4(r.runup_t_s) << " | "
      << g4(r.h1_m) << " | " << g4(r.h1_far_m) << " | " << g4(r.bore_speed_mps) << " | " << g4(r.wall_force_npm)
      << " | " << g4(r.ct_s) << " | " << r.status << " |\n";
  if (!tank)
    o << "| shallow-water jump | reflected bore | - | - | " << str("{:.4g}", b.h1) << " | " << str("{:.4g}", b.h1) << " | "
      << str("{:.4g}", b.speed) << " | " << str("{:.4g}", b.wall_force) << " (rho0 g h1^2/2) | - | theory |\n";
  o << "\nThe bore passes a gauge when the depth there, averaged over 0.1 s, crosses (h0 + h1)/2 of the theory's h1; its speed is "
       "the gauges' distance over the time between; h1 is the mean depth at the gauge nearest the wall from "
       "the time the bore passed the next one to the end (further up: from as long again after). The wall "
       "force is the mean over the run's last 0.1 s. The status judges a reflected bore against theory: "
    << str("{:.0f}", 100. * kBoreHeightTol) << " % on h1, " << str("{:.0f}", 100. * kBoreSpeedTol) << " % on the speed, "
    << str("{:.0f}", 100. * kBoreForceTol) << " % on the force.\n\n";
  bool jet = false;
  for (const auto& r : T.long_term) jet = jet || r.regime == "jet";
  if (jet) {
    o << "## The jet's sheet against the pressure impulse\n\n"
         "| solver | first column from the wall [m] | pressure-impulse surface speed there [m/s] | run-up rate over "
      << str("{:.3g}", G.h0 / G.v0 / 8.) << "-" << str("{:.3g}", 5. * G.h0 / G.v0 / 8.)
      << " s [m/s] | ratio |\n|---|---|---|---|---|\n";
    for (const auto& r : T.long_term) {
      if (r.regime != "jet") continue;
      o << "| " << long_name(r.solver) << " | " << str("{:.4g}", r.first_column_m) << " | "
        << str("{:.4g}", r.sheet_speed_theory_mps) << " | " << g4(r.sheet_speed_mps) << " | "
        << (r.sheet_speed_mps ? str("{:.2f}", *r.sheet_speed_mps / r.sheet_speed_theory_mps) : std::string("-"))
        << " |\n";
    }
    o << "\nIn the incompressible limit the sudden stop leaves the free surface at a distance x from the wall "
         "rising at (2 v0 / pi) ln coth(pi x / (4 h0)) (the pressure impulse's slope across the surface), "
         "without bound as x -> 0: the sheet on the wall is as fast as the first column of cells or particles "
         "lets it be, and its largest run-up grows with the resolution in both solvers. The run-up rate is "
         "the slope of the run-up over 1/8 to 5/8 of h0 / v0 after the impact (gravity takes g h0 / v0 from it).\n\n";
  }
  if (const auto& E = T.energy) {
    const std::size_t n = E->t.size() - 1;
    const double E0 = E->kinetic[0] + E->potential[0] + E->elastic[0];
    o << "## SPH energy budget (energy.csv)\n\n"
         "| t [s] | kinetic + potential + elastic [J/m] | brought in by the inflow [J/m] | taken out [J/m] | "
         "dissipated [J/m] |\n|---|---|---|---|---|\n";
    for (std::size_t i : {std::size_t{0}, n})
      o << "| " << str("{:.3g}", E->t[i]) << " | " << str("{:.6g}", E->kinetic[i] + E->potential[i] + E->elastic[i])
        << " | " << str("{:.6g}", E->inflow[i]) << " | " << str("{:.6g}", E->removed[i]) << " | "
        << str("{:.6g}", E->dissipated[i]) << " |\n";
    o << "\nDissipated: E(0) + inflow - taken out - E(t), the inflow counting each entering particle's "
         "kinetic, potential and elastic energy and the flow work across x = 0 (v0 times the pressure force "
         "on the section). Over the run: "
      << str("{:.4g}", E->loss_rate) << " W/m, " << str("{:.2f} %", 100. * E->loss_fraction)
      << " of E(0) + inflow (E(0) = " << str("{:.6g}", E0) << " J/m).";
    if (E->jump_rate > 0.)
      o << " The theory's bore dissipates " << str("{:.4g}", E->jump_rate)
        << " W/m (rho0 g h0 (v0 + w) (h1 - h0)^3 / (4 h0 h1)) once formed: the rest is the scheme's loss.";
    o << "\n";
  }
  if (s.experiment.name != scene::ExperimentName::none) o << experiment_markdown(in, T);
  return o.str();
}

}  // namespace impact::compare

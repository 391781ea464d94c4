/// \file long_term.cpp
#include "impact/compare/long_term.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "impact/compare/reference.hpp"

namespace impact::compare {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kForceWindow = 0.1;  ///< the wall force "at the end": mean over the run's last 0.1 s
constexpr double kGaugeSmoothing = 0.1;  ///< gauge depths are averaged over this window [s] before the front is sought

/// Centred moving mean of f over `window` of t.
std::vector<double> smoothed(const std::vector<double>& t, const std::vector<double>& f, double window) {
  std::vector<double> out(f.size());
  std::size_t a = 0, b = 0;
  double sum = 0.;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    while (b < t.size() && t[b] <= t[i] + 0.5 * window) {
      if (std::isfinite(f[b])) { sum += f[b]; ++n; }
      ++b;
    }
    while (t[a] < t[i] - 0.5 * window) {
      if (std::isfinite(f[a])) { sum -= f[a]; --n; }
      ++a;
    }
    out[i] = n ? sum / n : kNaN;
  }
  return out;
}

/// Least-squares slope of f over a <= t <= b; nullopt with fewer than 3 samples there.
std::optional<double> rise_speed(const std::vector<double>& t, const std::vector<double>& f, double a, double b) {
  double n = 0., st = 0., sf = 0., stt = 0., stf = 0.;
  for (std::size_t i = 0; i < t.size() && i < f.size(); ++i) {
    if (t[i] < a || t[i] > b || !std::isfinite(f[i])) continue;
    n += 1., st += t[i], sf += f[i], stt += t[i] * t[i], stf += t[i] * f[i];
  }
  const double var = stt - st * st / n;
  if (n < 3. || var <= 0.) return std::nullopt;
  return (stf - st * sf / n) / var;
}

std::string pct(double rel) { return fmt::format("{:+.1f} %", 100. * rel); }

}  // namespace

LongTermRow long_term_row(const scene::Scene& s, const Record& r) {
  const auto& G = s.geometry;
  LongTermRow row;
  row.solver = r.solver;
  row.fr = s.froude();
  const bool tank = s.regime() == scene::Regime::tank;
  row.regime = tank ? scene::to_string(scene::Regime::tank) : row.fr > 1. ? "jet" : "reflected bore";
  row.ct_s = r.ct_s;
  const Bore b = tank ? Bore{kNaN, kNaN, kNaN, kNaN} : reflected_bore(G.h0, G.v0, s.fluid.g, s.fluid.rho0);
  row.h1_theory_m = b.h1;
  row.bore_speed_theory_mps = b.speed;
  row.ref_force_npm = b.wall_force;
  if (r.t.empty()) {
    row.status = "no samples";
    return row;
  }
  const double t_end = r.t.back();

  if (!r.runup.empty()) {
    const auto it = std::max_element(r.runup.begin(), r.runup.end());
    row.runup_m = *it;
    row.runup_t_s = r.t[static_cast<std::size_t>(it - r.runup.begin())];
  }
  if (const double F = window_mean(r.t, r.wall_force, t_end - kForceWindow, t_end); std::isfinite(F))
    row.wall_force_npm = F;
  if (tank) {  // the water column's collapse: no bore theory (the experiments are its reference)
    row.status = "ok";
    return row;
  }

  // The bore: its front passes a gauge when the depth there (averaged over
  // 0.1 s: a weak bore is undular) crosses halfway from h0 to the theory's
  // h1; the depth behind it is the mean from the time it passed the next
  // gauge upstream (or, at the last gauge, as long again) to the end.
  std::vector<double> arrival;
  const double level = 0.5 * (G.h0 + b.h1);
  for (std::size_t k = 0; k < r.gauge_depth.size(); ++k)
    arrival.push_back(first_crossing(r.t, smoothed(r.t, r.gauge_depth[k], kGaugeSmoothing), level));
  if (arrival.size() >= 2 && std::isfinite(arrival[0]) && std::isfinite(arrival[1]) && arrival[1] > arrival[0]) {
    row.bore_speed_mps = std::abs(r.gauge_x[0] - r.gauge_x[1]) / (arrival[1] - arrival[0]);
    const double lag = arrival[1] - arrival[0];
    if (const double h = window_mean(r.t, r.gauge_depth[0], arrival[1], t_end); std::isfinite(h) && arrival[1] < t_end)
      row.h1_m = h;
    if (const double h = window_mean(r.t, r.gauge_depth[1], arrival[1] + lag, t_end); std::isfinite(h) &&
        arrival[1] + lag < t_end)
      row.h1_far_m = h;
  }

  if (row.regime == "jet") {
    row.first_column_m = 0.5 * (r.solver == "sph" ? s.sph.d0 : s.foam.cell);
    row.sheet_speed_theory_mps = impulse_surface_speed(row.first_column_m, G.h0, G.v0);
    row.sheet_speed_mps = rise_speed(r.t, r.runup, G.h0 / G.v0 / 8., 5. * G.h0 / G.v0 / 8.);
    row.status = "ok";
    return row;
  }
  if (!row.h1_m || !row.bore_speed_mps) {
    row.status = r.gauge_depth.size() < 2 ? "needs two [probes] gauges" : "no bore passed both gauges";
    return row;
  }
  std::string off;
  const double eh = *row.h1_m / b.h1 - 1., ew = *row.bore_speed_mps / b.speed - 1.;
  if (std::abs(eh) > kBoreHeightTol) off += " h1 " + pct(eh);
  if (std::abs(ew) > kBoreSpeedTol) off += " speed " + pct(ew);
  if (row.wall_force_npm) {
    const double ef = *row.wall_force_npm / b.wall_force - 1.;
    if (std::abs(ef) > kBoreForceTol) off += " force " + pct(ef);
  }
  row.status = off.empty() ? "ok" : "off theory:" + off;
  return row;
}

std::optional<EnergyBudget> energy_budget(const scene::Scene& s, const Record& r) {
  const std::size_t n = r.t.size();
  if (n < 2 || r.e_kinetic.size() != n) return std::nullopt;
  EnergyBudget e;
  e.t = r.t;
  e.kinetic = r.e_kinetic;
  e.potential = r.e_potential;
  e.elastic = r.e_elastic;
  e.inflow = r.e_inflow.size() == n ? r.e_inflow : std::vector<double>(n, 0.);
  e.removed = r.e_removed.size() == n ? r.e_removed : std::vector<double>(n, 0.);
  const double E0 = e.kinetic[0] + e.potential[0] + e.elastic[0];
  for (std::size_t i = 0; i < n; ++i)
    e.dissipated.push_back(E0 + e.inflow[i] - e.removed[i] - (e.kinetic[i] + e.potential[i] + e.elastic[i]));
  const double T = r.t.back() - r.t.front();
  e.loss_rate = T > 0. ? e.dissipated.back() / T : kNaN;
  e.loss_fraction = e.dissipated.back() / (E0 + e.inflow.back());
  const auto& G = s.geometry;
  if (s.froude() < 1. && !G.tank()) {
    const Bore b = reflected_bore(G.h0, G.v0, s.fluid.g, s.fluid.rho0);
    const double dh = b.h1 - G.h0;
    e.jump_rate = s.fluid.rho0 * s.fluid.g * G.h0 * (G.v0 + b.speed) * dh * dh * dh / (4. * G.h0 * b.h1);
  }
  return e;
}

}  // namespace impact::compare

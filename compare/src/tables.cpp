/// \file tables.cpp
#include "impact/compare/solvers.hpp"
#include "impact/scene/format.hpp"
#include "impact/compare/tables.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "impact/compare/paper.hpp"
#include "impact/compare/reference.hpp"

namespace impact::compare {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kShortTerm[] = {0.009, 0.010};
constexpr double kShortMean[] = {0.006, 0.010};  ///< window of the short term's time mean [s]
constexpr double kReproLimit = 0.10;             ///< repro_rel above this: "not reproducible"
constexpr double kShortWindow = 0.010;           ///< the short term's impulse window [s]

/// A CSV field: empty when there is no value.
std::string num(double v) { return std::isfinite(v) ? number(v) : std::string(); }
std::string num(const std::optional<double>& v) { return v ? num(*v) : std::string(); }

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}


/// Time integral of f - base over [0, T] by the trapezoidal rule; the stretch
/// before the first sample is taken at the first sample's value, the last
/// partial interval is interpolated, and a series whose last sample falls
/// less than one sample interval short of T is held at its last value to T
/// (a run's last sample may fall just short of its end time). NaN when the
/// series stops further short of T.
double impulse(const std::vector<double>& t, const std::vector<double>& f, double base, double T) {
  const double every = t.size() > 1 ? t[1] - t[0] : 0.;
  if (t.empty() || t.back() < T - every * (1. + 1e-9) - 1e-12 * T) return kNaN;
  double I = (f[0] - base) * std::min(t[0], T);
  for (std::size_t i = 1; i < t.size() && t[i - 1] < T; ++i) {
    const double t1 = std::min(t[i], T);
    const double f1 = f[i - 1] + (f[i] - f[i - 1]) * (t1 - t[i - 1]) / (t[i] - t[i - 1]);
    I += 0.5 * (f[i - 1] + f1 - 2. * base) * (t1 - t[i - 1]);
  }
  if (t.back() < T) I += (f.back() - base) * (T - t.back());
  return std::isfinite(I) ? I : kNaN;
}

/// Whether a run reaches time T: its last sample within one sample interval of it.
bool reaches(const Record& r, double T) {
  if (r.t.empty()) return false;
  const double every = r.t.size() > 1 ? r.t[1] - r.t[0] : 0.;
  return r.t.back() >= T - every * (1. + 1e-9) - 1e-12 * T;
}

/// The series at ts, taking the nearest end sample when ts lies within one
/// sample interval beyond the last (a run's last sample may fall just short
/// of its end time) or half of one before the first.
double at_snapshot(const Record& r, const std::vector<double>& f, double ts) {
  if (r.t.size() < 2) return kNaN;
  const double half = 0.5 * (r.t[1] - r.t[0]);
  if (ts > r.t.back() && ts <= r.t.back() + 2. * half) return f.back();
  if (ts < r.t.front() && ts >= r.t.front() - half) return f.front();
  return at(r.t, f, ts);
}

double end_of(const Record& r) { return r.t.empty() ? 0. : r.t.back(); }

/// At each sample, the largest wall pressure over the probes within h0/4 of
/// the still-water level, and the height of that probe (NaN without one).
struct NearLevel {
  std::vector<double> p, y;
};
NearLevel near_level(const Record& r, double h0) {
  NearLevel n;
  n.p.assign(r.t.size(), kNaN);
  n.y.assign(r.t.size(), kNaN);
  for (std::size_t k = 0; k < r.heights.size(); ++k) {
    if (std::abs(r.heights[k] - h0) > 0.25 * h0) continue;
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      const double p = r.probe[k][i];
      if (std::isfinite(p) && !(p <= n.p[i])) {
        n.p[i] = p;
        n.y[i] = r.heights[k];
      }
    }
  }
  return n;
}

/// A series of r at the times t (NaN where r lacks it or beyond one sample
/// interval past r's last sample, which is held to there).
std::vector<double> resampled(const Record* r, const std::vector<double>& f, const std::vector<double>& t) {
  std::vector<double> out(t.size(), kNaN);
  if (!r || f.size() != r->t.size() || r->t.size() < 2) return out;
  for (std::size_t i = 0; i < t.size(); ++i) out[i] = at_snapshot(*r, f, t[i]);
  return out;
}

/// Run-up and cavitated area of both runs on the SPH run's times (else OpenFOAM's).
ShortTermSeries wall_series(const Inputs& in) {
  ShortTermSeries S;
  const Record* grid = in.sph ? &*in.sph : (in.foam ? &*in.foam : nullptr);
  if (!grid) return S;
  S.t = grid->t;
  const Record* sph = in.sph ? &*in.sph : nullptr;
  const Record* foam = in.foam ? &*in.foam : nullptr;
  S.sph_runup = resampled(sph, sph ? sph->runup : std::vector<double>{}, S.t);
  S.foam_runup = resampled(foam, foam ? foam->runup : std::vector<double>{}, S.t);
  S.sph_runup_thick = resampled(sph, sph ? sph->runup_thick : std::vector<double>{}, S.t);
  S.foam_runup_thick = resampled(foam, foam ? foam->runup_thick : std::vector<double>{}, S.t);
  S.sph_area = resampled(sph, sph ? sph->area_at_floor : std::vector<double>{}, S.t);
  S.foam_area = resampled(foam, foam ? foam->area_at_floor : std::vector<double>{}, S.t);
  return S;
}

}  // namespace

std::vector<const Record*> Inputs::runs() const {
  std::vector<const Record*> r;
  if (sph) r.push_back(&*sph);
  if (foam) r.push_back(&*foam);
  return r;
}

Inputs make_inputs(scene::Scene scene, std::string scene_file, std::optional<Record> sph,
                   std::optional<Record> foam) {
  Inputs in{std::move(scene), std::move(scene_file), std::move(sph), std::move(foam), {}, {}, {}, {}};
  const scene::Scene& s = in.scene;
  for (const Record* r : in.runs())
    if (r->heights != s.probes.heights)
      throw ReadError(r->source + ": probe heights differ from the scene's " + in.scene_file);
  if (!s.physics.compressible) return in;  // an artificial sound speed: no acoustics to compare with
  const double tv = acoustic_validity(s.geometry.L, s.fluid.c0);
  std::vector<double> grid;
  if (in.sph) grid = in.sph->t;
  else if (in.foam) grid = in.foam->t;
  else
    for (double t = 0.; t <= s.run.end_time * (1. + 1e-9); t += s.probes.interval) grid.push_back(t);
  Record& a = in.acoustic;
  a.solver = "acoustic";
  a.source = "linear acoustics in a strip (SPEC 5), valid to 2 L / c0";
  a.settings = "strip series, summed to 1e-4 of p_J";
  a.heights = s.probes.heights;
  a.probe.assign(a.heights.size(), {});
  for (double t : grid) {
    if (t >= tv) break;
    a.t.push_back(t);
    const auto p = acoustic_wall_pressure(a.heights, t, s.geometry.h0, s.fluid.c0, s.p_J());
    for (std::size_t k = 0; k < p.size(); ++k) a.probe[k].push_back(p[k] + s.hydrostatic(a.heights[k]));
  }
  return in;
}

std::vector<double> very_short_times(const scene::Scene& s) {
  std::vector<double> st;
  for (double t : s.run.snapshot_times)
    if (t <= 10. * s.acoustic_time()) st.push_back(t);
  return st;
}

Tables make_tables(const Inputs& in) {
  const scene::Scene& s = in.scene;
  const double pJ = s.p_J(), c0 = s.fluid.c0, tA = s.acoustic_time();
  const auto& G = s.geometry;
  Tables T;
  if (!s.physics.compressible) {  // the long term
    for (const Record* r : in.runs()) T.long_term.push_back(long_term_row(s, *r));
    if (in.sph) T.energy = energy_budget(s, *in.sph);
    T.short_series = wall_series(in);
    if (in.experiment)
      T.dam_break = dam_break_rows(s, *in.experiment, in.sph ? &*in.sph : nullptr, in.foam ? &*in.foam : nullptr);
    return T;
  }

  // Very short term: field peak at each very-short ST.
  for (double st : very_short_times(s)) {
    for (const Record* r : in.runs()) {
      const double p = at_snapshot(*r, r->p_max, st);
      std::optional<double> ct;  // computing time to this ST, when the run records it
      if (!r->ct.empty()) ct = at_snapshot(*r, r->ct, st);
      if (std::isfinite(p)) T.very_short.push_back({r->solver, c0, st, p, pJ, p / pJ - 1., ct});
    }
    if (const auto pp = paper_panel(G.h0, G.v0, G.L, s.fluid.rho0, c0, st)) {
      T.very_short.push_back({"paper-sph", c0, st, pp->sph_pa, pJ, pp->sph_pa / pJ - 1., pp->sph_ct});
      T.very_short.push_back({"paper-flow3d", c0, st, pp->flow3d_pa, pJ, pp->flow3d_pa / pJ - 1., pp->flow3d_ct});
    }
    T.very_short.push_back({"analytic", c0, st, pJ, pJ, 0., std::nullopt});
  }

  // Bed-probe agreement over the plateau, the relief and the whole impact.
  const double t_all = std::min({1e-3, acoustic_validity(G.L, c0), s.run.end_time});
  const struct { const char* name; double t0, t1; } windows[] = {
      {"plateau", 0.1 * tA, 0.9 * tA}, {"relief", 1.05 * tA, 1.4 * tA}, {"all", 1e-3 * s.probes.interval, t_all}};
  auto series = [](const Record& r) {
    return [&r](double t) { return at(r.t, r.probe[0], t); };
  };
  std::vector<std::pair<const Record*, const Record*>> pairs;
  for (const Record* r : in.runs()) pairs.emplace_back(r, &in.acoustic);
  if (in.sph && in.foam) pairs.emplace_back(&*in.sph, &*in.foam);
  for (const auto& [a, b] : pairs)
    for (const auto& w : windows) {
      const WindowError e = window_error(a->t, a->probe[0], series(*b), w.t0, w.t1, pJ);
      T.wall_agreement.push_back({c0, a->solver + "-" + b->solver, w.name, w.t0, w.t1, e.rms_rel, e.peak_rel, e.samples});
    }

  // Wall pressure impulse (impact part, the still layer's hydrostatic taken off).
  double t_imp = std::min(acoustic_validity(G.L, c0), s.run.end_time);
  for (const Record* r : in.runs()) t_imp = std::min(t_imp, end_of(*r));
  if (!in.acoustic.t.empty()) t_imp = std::min(t_imp, end_of(in.acoustic));
  auto probe_impulses = [&](double window) {  // one row per probe height
    for (std::size_t k = 0; k < s.probes.heights.size(); ++k) {
      const double y = s.probes.heights[k], base = s.hydrostatic(y);
      ImpulseRow row{y, window, pressure_impulse(y, G.h0, s.fluid.rho0, G.v0),
                     impulse(in.acoustic.t, in.acoustic.probe[k], base, window), std::nullopt, std::nullopt};
      if (in.sph) row.sph = impulse(in.sph->t, in.sph->probe[k], base, window);
      if (in.foam) row.foam = impulse(in.foam->t, in.foam->probe[k], base, window);
      T.impulse.push_back(row);
    }
  };
  probe_impulses(t_imp);
  // Over the short term, 0-0.01 s, where a run reaches it: each probe, and
  // the whole wall (force impulse per width against the depth integral of P).
  bool reach = false;
  for (const Record* r : in.runs()) reach = reach || reaches(*r, kShortWindow);
  // (not again where the window above already is 0-0.01 s, at c0 <= 800 m/s)
  const bool again = std::abs(t_imp - kShortWindow) > s.probes.interval;
  if (reach && again) probe_impulses(kShortWindow);
  if (reach) {
    const int n = 400;  // the depth integral of P(y), Simpson's rule
    double P = 0.;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1. : (i % 2 ? 4. : 2.);
      P += w * pressure_impulse(G.h0 * i / n, G.h0, s.fluid.rho0, G.v0);
    }
    P *= G.h0 / (3. * n);
    const double F_still = s.physics.gravity ? 0.5 * s.fluid.rho0 * s.fluid.g * G.h0 * G.h0 : 0.;
    ImpulseRow wall{kNaN, kShortWindow, P, kNaN, std::nullopt, std::nullopt};
    if (in.sph) wall.sph = impulse(in.sph->t, in.sph->wall_force, F_still, kShortWindow);
    if (in.foam) wall.foam = impulse(in.foam->t, in.foam->wall_force, F_still, kShortWindow);
    T.impulse.push_back(wall);
  }

  // Short term: the largest wall pressure within h0/4 of the still-water
  // level at each ST, its time mean over 6-10 ms, and its change in the runs
  // repeated with v0 x 1.01.
  auto repro_of = [&](const Record* r) -> const Record* {
    const auto& rep = r == (in.sph ? &*in.sph : nullptr) ? in.sph_repro : in.foam_repro;
    return rep ? &*rep : nullptr;
  };
  for (double st : kShortTerm) {
    for (const Record* r : in.runs()) {
      ShortTermRow row{r->solver, c0, st, {}, {}, {}, {}, {}, r->ct_s, ""};
      if (!reaches(*r, st)) {
        row.status = "not run (run ends at " + fmt("%.3g", end_of(*r)) + " s)";
        T.short_term.push_back(row);
        continue;
      }
      const NearLevel n = near_level(*r, G.h0);
      const double p = at_snapshot(*r, n.p, st);
      if (!std::isfinite(p)) {
        row.status = "no probe within h0/4 of the still-water level";
        T.short_term.push_back(row);
        continue;
      }
      row.peak_pa = p;
      row.peak_abs_pa = p + s.fluid.p_atm;
      row.y_m = at_snapshot(*r, n.y, st);
      if (const double m = window_mean(r->t, n.p, kShortMean[0], kShortMean[1]); std::isfinite(m)) row.mean_pa = m;
      if (!r->ct.empty()) row.ct_s = at_snapshot(*r, r->ct, st);
      row.status = "ok";
      if (const Record* rep = repro_of(r)) {
        const double q = reaches(*rep, st) ? at_snapshot(*rep, near_level(*rep, G.h0).p, st) : kNaN;
        if (std::isfinite(q)) {
          row.repro_rel = std::abs(q - p) / std::abs(p);
          if (*row.repro_rel > kReproLimit) row.status = "not reproducible";
        }
      }
      T.short_term.push_back(row);
    }
    if (const auto pp = paper_panel(G.h0, G.v0, G.L, s.fluid.rho0, c0, st)) {
      const char* why = "paper: peak of the field; gauge or absolute not stated";
      T.short_term.push_back({"paper-sph", c0, st, pp->sph_pa, {}, {}, {}, {}, pp->sph_ct, why});
      T.short_term.push_back({"paper-flow3d", c0, st, pp->flow3d_pa, {}, {}, {}, {}, pp->flow3d_ct, why});
    }
  }

  // Run-up and cavitated area, on the SPH run's times (else OpenFOAM's).
  T.short_series = wall_series(in);

  return T;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".part";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
    f << text;
    f.close();
    if (!f) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

namespace {
/// runup.csv: both solvers' run-up, highest wet point and two thick, on one time grid.
void write_runup_csv(const ShortTermSeries& S, const std::filesystem::path& dir) {
  std::ostringstream rc;
  rc << "t,sph_m,foam_m,sph_thick_m,foam_thick_m\n";
  for (std::size_t i = 0; i < S.t.size(); ++i)
    rc << num(S.t[i]) << "," << num(S.sph_runup[i]) << "," << num(S.foam_runup[i]) << "," << num(S.sph_runup_thick[i])
       << "," << num(S.foam_runup_thick[i]) << "\n";
  write_file(dir / "runup.csv", rc.str());
}

std::string wall_pressure_csv(const Record& r) {
  std::ostringstream o;
  o << "t";
  for (double y : r.heights) o << ",y=" << num(y);
  o << "\n";
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    o << num(r.t[i]);
    for (const auto& p : r.probe) o << "," << num(p[i]);
    o << "\n";
  }
  return o.str();
}

std::string pct(double rel) { return std::isfinite(rel) ? fmt("%+.1f %%", 100. * rel) : "-"; }
std::string mpa(double pa) { return std::isfinite(pa) ? fmt("%.3f", pa / 1e6) : "-"; }
std::string seconds(const std::optional<double>& s) {
  return s && std::isfinite(*s) ? fmt("%.3g", *s) : "-";
}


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
      o << "- " << long_name(r->solver) << " nearest particle pair over the run: " << fmt("%.3f", *it / s.sph.d0)
        << " d0 at t = " << fmt("%.4g", r->t[static_cast<std::size_t>(it - r->pair_min.begin())]) << " s\n";
    }
    if (r->e_kinetic.size() == r->t.size() && r->t.size() > 1) {
      auto E = [&](std::size_t i) { return r->e_kinetic[i] + r->e_potential[i] + r->e_elastic[i]; };
      const std::size_t n = r->t.size() - 1;
      o << "- " << long_name(r->solver) << " energy budget: kinetic + potential + elastic "
        << fmt("%.6g", E(0)) << " J/m at t = 0, " << fmt("%.6g", E(n)) << " J/m at " << fmt("%.3g", r->t[n])
        << " s (" << pct(E(n) / E(0) - 1.) << "; elastic " << fmt("%.4g", r->e_elastic[n]) << " J/m)\n";
    }
    if (r->water_volume.size() == r->t.size() && !r->t.empty()) {
      const double v0 = s.geometry.h0 * s.geometry.water_length();
      o << "- " << long_name(r->solver) << " water volume: " << fmt("%+.4f %%", 100. * (r->water_volume.back() / v0 - 1.))
        << " of h0 column at " << fmt("%.3g", r->t.back()) << " s (it grows where the water is in tension: "
        << "cavitated water, or water created at pMin by a solver that clips there)\n";
    }
    if (r->water_mass.size() == r->t.size() && r->t.size() > 1)
      o << "- " << long_name(r->solver) << " water mass: " << fmt("%+.4f %%", 100. * (r->water_mass.back() / r->water_mass.front() - 1.))
        << " from the first sample to " << fmt("%.3g", r->t.back()) << " s\n";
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
    o << "| " << num(s.fluid.c0) << " | " << fmt("%.1e", st) << " |";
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
    o << "| " << r.pair << " | " << r.window << " | " << fmt("%.3f", 1e3 * r.t0) << " - "
      << fmt("%.3f", 1e3 * r.t1) << " | " << fmt("%.2f", 100. * r.rms_rel) << " | "
      << fmt("%.2f", 100. * r.peak_rel) << " | " << r.samples << " |\n";
  o << "\nplateau: 0.1-0.9 h0/c0 (the bed holds p_J); relief: 1.05-1.4 h0/c0 (the surface "
       "rarefaction arrives); all: from impact to min(1 ms, 2 L/c0, end of run).\n\n";

  if (!T.impulse.empty()) {
    o << "## Wall pressure impulse [Pa s] (hydrostatic part removed)\n\n"
         "| y [m] | window [ms] | Cooker-Peregrine P(y) | acoustic series | SPH | OpenFOAM |\n|---|---|---|---|---|---|\n";
    auto pas = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? fmt("%.1f", *v) : "-"; };
    for (const auto& r : T.impulse)
      o << "| " << (std::isfinite(r.y) ? num(r.y) : "whole wall [N s/m]") << " | " << fmt("%.3g", 1e3 * r.window_s)
        << " | " << pas(r.cooker_peregrine) << " | " << pas(r.acoustic) << " | " << pas(r.sph) << " | "
        << pas(r.foam) << " |\n";
    o << "\nP(y) is the limit of the acoustic impulse for long times; over a window of a few h0/c0 "
         "the acoustic column shows how far that limit is (the series holds to 2 L/c0 only). With "
         "cavitation the impulse over the short term need not equal P(y).\n\n";
  }

  o << "## Short term: peak wall pressure within h0/4 of the still-water level\n\n"
       "| solver | ST [s] | gauge [Pa] | absolute [Pa] | y [m] | mean 6-10 ms [Pa] | v0 x 1.01 change | CT [s] | status |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  auto g4 = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? fmt("%.4g", *v) : "-"; };
  for (const auto& r : T.short_term)
    o << "| " << long_name(r.solver) << " | " << num(r.st) << " | " << g4(r.peak_pa) << " | " << g4(r.peak_abs_pa)
      << " | " << g4(r.y_m) << " | " << g4(r.mean_pa) << " | "
      << (r.repro_rel ? fmt("%.1f %%", 100. * *r.repro_rel) : "-") << " | " << g4(r.ct_s) << " | " << r.status
      << " |\n";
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


/// The dam break against its experiment (dam_break.csv): the rows, how
/// each is measured, and the data's sources.
std::string experiment_markdown(const Inputs& in, const Tables& T) {
  const scene::Scene& s = in.scene;
  std::ostringstream o;
  auto pc = [](double f) { return fmt("%g %%", 100. * f); };
  o << "## Against experiment (dam_break.csv)\n\n";
  if (!in.experiment) {
    o << "No experiment data was read (compare report --data DIR).\n";
    return o.str();
  }
  o << dam_break_markdown(T.dam_break) << "\n";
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
      << fmt("%g", kImpactSpan) << " of the first time it reaches " << fmt("%g", kImpactLevel)
      << " (the first peak), peak_t: when; mean_3_5: the time mean over " << fmt("%g", kMeanFrom)
      << " <= t sqrt(g / H) <= " << fmt("%g", kMeanTo)
      << ". Sensor 2 (0.015 m) is held to the experiment's 2.5-97.5 % band over its repeated runs (the band's "
         "first peaks, the band's means), its peak time to the median's within "
      << pc(kPeakTimeTol)
      << "; sensors 1, 3 and 4 are digitised single curves: reported. Figure: sensors.png.\n\n";
  o << "Data (data/, line 1 of each file):\n\n";
  for (const auto& f : in.experiment->files) o << "- " << f << "\n";
  o << "\n";
  return o.str();
}

std::string long_term_markdown(const Inputs& in, const Tables& T) {
  const scene::Scene& s = in.scene;
  const auto& G = s.geometry;
  std::ostringstream o;
  auto g4 = [](const std::optional<double>& v) { return v && std::isfinite(*v) ? fmt("%.4g", *v) : "-"; };
  o << "# " << s.name << ": tables\n\n";
  const bool tank = G.tank();
  o << "Scene file `" << in.scene_file << "`: ";
  if (tank)
    o << "a tank 0 <= x <= " << num(G.L) << " m, the water column " << num(G.water_length()) << " m long and " << num(G.h0)
      << " m deep at v0 = " << num(G.v0) << " m/s collapsing against the wall at x = L";
  else
    o << "inflow of h0 = " << num(G.h0) << " m at v0 = " << num(G.v0) << " m/s (Fr = " << fmt("%.3g", s.froude())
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
      o << "- " << long_name(r->solver) << " compressibility: largest Mach number " << fmt("%.3f", m)
        << ", largest |rho/rho0 - 1| " << fmt("%.2f %%", 100. * d) << "\n";
    }
    if (r->water_volume.size() == r->t.size() && !r->t.empty()) {
      const double expected = G.h0 * G.water_length() + (s.physics.inflow ? G.h0 * G.v0 * r->t.back() : 0.);
      o << "- " << long_name(r->solver) << " water volume at " << fmt("%.3g", r->t.back()) << " s: "
        << fmt("%.5g", r->water_volume.back()) << " m2/m against h0 (column + v0 t) = " << fmt("%.5g", expected) << " ("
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
    o << "| shallow-water jump | reflected bore | - | - | " << fmt("%.4g", b.h1) << " | " << fmt("%.4g", b.h1) << " | "
      << fmt("%.4g", b.speed) << " | " << fmt("%.4g", b.wall_force) << " (rho0 g h1^2/2) | - | theory |\n";
  o << "\nThe bore passes a gauge when the depth there, averaged over 0.1 s, crosses (h0 + h1)/2 of the theory's h1; its speed is "
       "the gauges' distance over the time between; h1 is the mean depth at the gauge nearest the wall from "
       "the time the bore passed the next one to the end (further up: from as long again after). The wall "
       "force is the mean over the run's last 0.1 s. The status judges a reflected bore against theory: "
    << fmt("%.0f", 100. * kBoreHeightTol) << " % on h1, " << fmt("%.0f", 100. * kBoreSpeedTol) << " % on the speed, "
    << fmt("%.0f", 100. * kBoreForceTol) << " % on the force.\n\n";
  bool jet = false;
  for (const auto& r : T.long_term) jet = jet || r.regime == "jet";
  if (jet) {
    o << "## The jet's sheet against the pressure impulse\n\n"
         "| solver | first column from the wall [m] | pressure-impulse surface speed there [m/s] | run-up rate over "
      << fmt("%.3g", G.h0 / G.v0 / 8.) << "-" << fmt("%.3g", 5. * G.h0 / G.v0 / 8.)
      << " s [m/s] | ratio |\n|---|---|---|---|---|\n";
    for (const auto& r : T.long_term) {
      if (r.regime != "jet") continue;
      o << "| " << long_name(r.solver) << " | " << fmt("%.4g", r.first_column_m) << " | "
        << fmt("%.4g", r.sheet_speed_theory_mps) << " | " << g4(r.sheet_speed_mps) << " | "
        << (r.sheet_speed_mps ? fmt("%.2f", *r.sheet_speed_mps / r.sheet_speed_theory_mps) : std::string("-"))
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
      o << "| " << fmt("%.3g", E->t[i]) << " | " << fmt("%.6g", E->kinetic[i] + E->potential[i] + E->elastic[i])
        << " | " << fmt("%.6g", E->inflow[i]) << " | " << fmt("%.6g", E->removed[i]) << " | "
        << fmt("%.6g", E->dissipated[i]) << " |\n";
    o << "\nDissipated: E(0) + inflow - taken out - E(t), the inflow counting each entering particle's "
         "kinetic, potential and elastic energy and the flow work across x = 0 (v0 times the pressure force "
         "on the section). Over the run: "
      << fmt("%.4g", E->loss_rate) << " W/m, " << fmt("%.2f %%", 100. * E->loss_fraction)
      << " of E(0) + inflow (E(0) = " << fmt("%.6g", E0) << " J/m).";
    if (E->jump_rate > 0.)
      o << " The theory's bore dissipates " << fmt("%.4g", E->jump_rate)
        << " W/m (rho0 g h0 (v0 + w) (h1 - h0)^3 / (4 h0 h1)) once formed: the rest is the scheme's loss.";
    o << "\n";
  }
  if (s.experiment.name != scene::ExperimentName::none) o << experiment_markdown(in, T);
  return o.str();
}
}  // namespace

namespace {

/// The very-short and short-term tables of an acoustic scene.
void write_acoustic_tables(const Tables& T, const std::filesystem::path& dir) {
  std::ostringstream vs;
  vs << "solver,c0,st,peak_pa,pj_pa,rel_err,ct_s\n";
  for (const auto& r : T.very_short)
    vs << r.solver << "," << num(r.c0) << "," << num(r.st) << "," << num(r.peak_pa) << ","
       << num(r.pj_pa) << "," << num(r.rel_err) << "," << num(r.ct_s) << "\n";
  write_file(dir / "very_short.csv", vs.str());

  std::ostringstream wa;
  wa << "c0,pair,window,rms_rel,peak_rel\n";
  for (const auto& r : T.wall_agreement)
    wa << num(r.c0) << "," << r.pair << "," << r.window << "," << num(r.rms_rel) << "," << num(r.peak_rel) << "\n";
  write_file(dir / "wall_agreement.csv", wa.str());

  std::ostringstream im;
  im << "y,window_s,cooker_peregrine_pas,acoustic_pas,sph_pas,foam_pas\n";
  for (const auto& r : T.impulse)
    im << num(r.y) << "," << num(r.window_s) << "," << num(r.cooker_peregrine) << "," << num(r.acoustic)
       << "," << num(r.sph) << "," << num(r.foam) << "\n";
  write_file(dir / "wall_impulse.csv", im.str());

  std::ostringstream st;
  st << "solver,c0,st,peak_pa,peak_abs_pa,y_m,mean_pa,repro_rel,ct_s,status\n";
  for (const auto& r : T.short_term)
    st << r.solver << "," << num(r.c0) << "," << num(r.st) << "," << num(r.peak_pa) << ","
       << num(r.peak_abs_pa) << "," << num(r.y_m) << "," << num(r.mean_pa) << "," << num(r.repro_rel) << ","
       << num(r.ct_s) << ",\"" << r.status << "\"\n";
  write_file(dir / "short_term.csv", st.str());

  const auto& S = T.short_series;
  write_runup_csv(S, dir);
  std::ostringstream cv;
  cv << "t,sph_m2,foam_m2\n";
  for (std::size_t i = 0; i < S.t.size(); ++i)
    cv << num(S.t[i]) << "," << num(S.sph_area[i]) << "," << num(S.foam_area[i]) << "\n";
  write_file(dir / "cavitation.csv", cv.str());
}

/// The long-term tables of an incompressible scene.
void write_long_term_tables(const Inputs& in, const Tables& T, const std::filesystem::path& dir) {
  std::ostringstream lt;
  lt << "solver,fr,regime,runup_m,runup_t_s,h1_m,h1_theory_m,bore_speed_mps,bore_speed_theory_mps,"
        "wall_force_npm,ref_force_npm,ct_s,status\n";
  for (const auto& r : T.long_term)
    lt << r.solver << "," << num(r.fr) << "," << r.regime << "," << num(r.runup_m) << "," << num(r.runup_t_s) << ","
       << num(r.h1_m) << "," << num(r.h1_theory_m) << "," << num(r.bore_speed_mps) << ","
       << num(r.bore_speed_theory_mps) << "," << num(r.wall_force_npm) << "," << num(r.ref_force_npm) << ","
       << num(r.ct_s) << ",\"" << r.status << "\"\n";
  write_file(dir / "long_term.csv", lt.str());

  write_runup_csv(T.short_series, dir);

  if (const auto& E = T.energy) {
    std::ostringstream en;
    en << "t,kinetic,potential,elastic,inflow,removed,dissipated\n";
    for (std::size_t i = 0; i < E->t.size(); ++i)
      en << num(E->t[i]) << "," << num(E->kinetic[i]) << "," << num(E->potential[i]) << "," << num(E->elastic[i])
         << "," << num(E->inflow[i]) << "," << num(E->removed[i]) << "," << num(E->dissipated[i]) << "\n";
    write_file(dir / "energy.csv", en.str());
  }

  // The water depth at the gauges, each run on its own times.
  std::ostringstream ga;
  ga << "solver,t";
  for (double x : in.scene.probes.gauges) ga << ",x=" << num(x);
  ga << "\n";
  for (const Record* r : in.runs()) {
    if (r->gauge_depth.size() != in.scene.probes.gauges.size()) continue;
    for (std::size_t i = 0; i < r->t.size(); ++i) {
      ga << r->solver << "," << num(r->t[i]);
      for (const auto& d : r->gauge_depth) ga << "," << num(d[i]);
      ga << "\n";
    }
  }
  write_file(dir / "gauges.csv", ga.str());

  if (in.scene.experiment.name != scene::ExperimentName::none) write_file(dir / "dam_break.csv", dam_break_csv(T.dam_break));
}

}  // namespace

void write_tables(const Inputs& in, const Tables& T, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  if (in.scene.physics.compressible) write_acoustic_tables(T, dir);
  else write_long_term_tables(in, T, dir);

  std::ostringstream ru;

  ru << "solver,scene,settings,ct_s,steps,source\n";
  for (const Record* r : in.runs())
    ru << r->solver << "," << in.scene.name << ",\"" << r->settings << "\"," << num(r->ct_s) << "," << r->steps
       << ",\"" << r->source << "\"\n";
  write_file(dir / "runs.csv", ru.str());

  for (const Record* r : in.runs()) {
    write_file(dir / ("wall_pressure_" + r->solver + ".csv"), wall_pressure_csv(*r));
    std::ostringstream ts;  // the run's other time series
    const bool energy = r->e_kinetic.size() == r->t.size();
    const bool volume = r->water_volume.size() == r->t.size();
    const bool mass = r->water_mass.size() == r->t.size();
    const bool pairs = r->pair_min.size() == r->t.size();
    ts << "t,p_max,p_max_x,p_max_y,wall_force" << (energy ? ",e_kinetic,e_potential,e_elastic" : "")
       << (volume ? ",water_volume" : "") << (mass ? ",water_mass" : "") << (pairs ? ",pair_min" : "")
       << (r->ct.size() == r->t.size() ? ",ct" : "") << "\n";
    for (std::size_t i = 0; i < r->t.size(); ++i) {
      ts << num(r->t[i]) << "," << num(r->p_max[i]) << "," << num(r->p_max_x[i]) << "," << num(r->p_max_y[i]) << ","
         << num(r->wall_force[i]);
      if (energy) ts << "," << num(r->e_kinetic[i]) << "," << num(r->e_potential[i]) << "," << num(r->e_elastic[i]);
      if (volume) ts << "," << num(r->water_volume[i]);
      if (mass) ts << "," << num(r->water_mass[i]);
      if (pairs) ts << "," << num(r->pair_min[i]);
      if (r->ct.size() == r->t.size()) ts << "," << num(r->ct[i]);
      ts << "\n";
    }
    write_file(dir / ("series_" + r->solver + ".csv"), ts.str());
  }
  if (in.scene.physics.compressible) {
    write_file(dir / "wall_pressure_acoustic.csv", wall_pressure_csv(in.acoustic));
    write_file(dir / "tables.md", markdown(in, T));
  } else {
    write_file(dir / "tables.md", long_term_markdown(in, T));
  }
}

}  // namespace impact::compare

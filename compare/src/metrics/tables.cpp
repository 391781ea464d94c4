/// \file tables.cpp
/// \brief The tables' figures: the inputs (both runs and the acoustic
///        reference) and every table of a scene, computed in memory.
#include "impact/compare/solvers.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/format.hpp"
#include "../report/text.hpp"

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

namespace {

constexpr double kShortMean[] = {0.006, 0.010};  ///< window of the short term's time mean [s]
constexpr double kReproLimit = 0.10;             ///< repro_rel above this: "not reproducible"
constexpr double kShortWindow = 0.010;           ///< the short term's impulse window [s]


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
  if (s.regime() != scene::Regime::acoustic) return in;  // an artificial sound speed: no acoustics to compare with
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
  if (s.regime() != scene::Regime::acoustic) {  // the long term or a tank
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
  for (double st : scene::kShortTermTimes) {
    for (const Record* r : in.runs()) {
      ShortTermRow row{r->solver, c0, st, {}, {}, {}, {}, {}, r->ct_s, ""};
      if (!reaches(*r, st)) {
        row.status = "not run (run ends at " + str("{:.3g}", end_of(*r)) + " s)";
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


}  // namespace impact::compare

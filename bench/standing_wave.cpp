/// \file standing_wave.cpp
/// \brief The numerical energy loss of an SPH scheme on a linear standing
///        wave, measured so that it can be trusted.
///
/// The wave is the first sloshing mode of a closed tank, 1 m long, H = 0.5 m
/// deep, 50 particles over the depth (d0 = 0.01 m), started at rest under the
/// surface H + a cos(k x), a = 0.02 m, k = pi / L, with its hydrostatic
/// pressure. Linear theory: omega^2 = g k tanh(k H), T = 1.18 s, and the
/// energy (1/4) rho g a^2 L = 0.98 J/m is exchanged between potential and
/// kinetic twice a period. The physical loss is viscous: Lamb (Hydrodynamics,
/// sec. 348), the energy decays as exp(-4 nu k^2 t), 4 nu k^2 T = 4.7e-5 per
/// period for water behind free-slip walls. Everything above that is the
/// scheme's.
///
/// The scheme is a scene file's (default scenes/dambreak-lobovsky.toml, the
/// shipped long-time scheme): its [fluid] gamma and nu, [physics] terms, [sph]
/// and [checks] keys; the geometry is the tank's own, and the scene's c0 is
/// scaled from its depth h0 to H at the same c0 / sqrt(g h0) (20 sqrt(g H)
/// for the default scene). What is measured:
///  - the loss per period from the peaks of the kinetic energy (twice a
///    period): 1 - (E_last / E_first)^(1 / periods between them);
///  - the loss per period from the fitted mode: the amplitude A(t) of
///    cos(k x) fitted by least squares (with a constant) to the surface height
///    at 41 x across the tank, its extremes, and a least-squares fit of
///    log |A| at the extremes against time (the envelope), 1 - exp(2 slope T);
///  - an energy budget: the power of each term (Solver::term_power) every few
///    steps, integrated in time, per term; it closes when the change of the
///    total energy equals the sum of the terms' work (gravity's is the
///    potential energy's loss), and the residual is what the time integrator
///    (and the particle shifting, which is no term) did; each term's work is
///    split by where its particles are: within 2h of a side wall, else of the
///    fitted free surface, else of the bed, else the bulk;
///  - with --still, the same scheme on the still tank (a = 0) for the same
///    time: its largest kinetic energy as a fraction of the wave's energy, the
///    scheme's spurious motion against the signal;
///  - the checks that stopped a run (impact::sph::Blowup) and the CT.
///
///   standing_wave [--scene FILE] [--periods N] [--h-over-d0 X] [--kernel K]
///                 [--set table.key=value]... [--still] [--power-every N] [--series FILE]
///
/// The last line of output is `loss per period: X %`, the kinetic-energy
/// peaks' figure of the wave run.
#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "impact/scene/scene.hpp"
#include "impact/sph/checks.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/observables.hpp"
#include "impact/sph/solver.hpp"

using namespace impact;
using namespace impact::sph;

namespace {

constexpr double kLength = 1.0, kDepth = 0.5, kAmplitude = 0.02, kD0 = 0.01;
constexpr int kGauges = 41;            // surface heights across the tank for the mode fit
constexpr int kSamplesPerPeriod = 200;  // observables sampled this often
/// Where a particle's power is tallied: within 2h of a side wall, else of the
/// free surface (the fitted mode's), else of the bed, else the bulk.
enum Region : std::uint8_t { kSideWalls, kSurface, kBed, kBulk };
constexpr int kRegions = 4;
static_assert(kRegions == impact::sph::TermPower::kRegions);

/// The tank: water 0 <= x <= kLength under the surface H + a cos(k x) at rest
/// with its hydrostatic pressure below that surface; bed and two walls of
/// boundary_layers() rows.
Particles tank(const scene::Scene& c, double amplitude) {
  const double rho0 = c.fluid.rho0, g = c.fluid.g, k = std::numbers::pi / kLength, d0 = c.sph.d0;
  const Tait eos(rho0, c.fluid.c0, c.fluid.gamma);
  Particles P;
  const int nx = static_cast<int>(std::lround(kLength / d0));
  for (int i = 0; i < nx; ++i) {
    const double x = (i + 0.5) * d0, eta = kDepth + amplitude * std::cos(k * x);
    for (int j = 0; (j + 0.5) * d0 < eta; ++j) {
      const double y = (j + 0.5) * d0, rho = eos.density(rho0 * g * (eta - y));
      P.add(Kind::fluid, x, y, 0., 0., rho, rho * d0 * d0);
    }
  }
  const double t = c.boundary_layers() * d0, top = 2. * kDepth;
  auto hydro = [&](double y) { return y < kDepth ? rho0 * g * (kDepth - y) : 0.; };
  add_boundary_block(P, Kind::bed, 0., kLength, -t, 0., d0, rho0, 0., 1., eos, hydro);
  add_boundary_block(P, Kind::wall, -t, 0., -t, 0., d0, rho0, 0., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, kLength, kLength + t, -t, 0., d0, rho0, 0., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, -t, 0., 0., top, d0, rho0, 1., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, kLength, kLength + t, 0., top, d0, rho0, -1., 0., eos, hydro);
  return P;
}

/// Least squares of the surface height's deviation from H onto cos(k x) and
/// a constant, over gauges x_i: the mode's amplitude.
class ModeFit {
 public:
  ModeFit(double k, double h_gauge) : k_(k), h_(h_gauge) {
    // gauges clear of the walls by the gauge's support 2 h
    const double x0 = 2. * h_gauge, x1 = kLength - 2. * h_gauge;
    for (int i = 0; i < kGauges; ++i) {
      x_[i] = x0 + (x1 - x0) * i / (kGauges - 1);
      c_[i] = std::cos(k * x_[i]);
      sc_ += c_[i];
      scc_ += c_[i] * c_[i];
    }
    det_ = kGauges * scc_ - sc_ * sc_;
  }
  [[nodiscard]] double k() const noexcept { return k_; }
  [[nodiscard]] double amplitude(const Particles& P) const {
    double sy = 0., scy = 0.;
    for (int i = 0; i < kGauges; ++i) {
      const double e = depth_at(P, x_[i], h_) - kDepth;
      sy += e;
      scy += c_[i] * e;
    }
    return (kGauges * scy - sc_ * sy) / det_;
  }

 private:
  double k_, h_;
  double x_[kGauges] = {}, c_[kGauges] = {};
  double sc_ = 0., scc_ = 0., det_ = 1.;
};

/// The extreme of y near sample i (a parabola through i - 1, i, i + 1).
struct Extreme {
  double t, y;
};
Extreme refine(const std::vector<double>& t, const std::vector<double>& y, std::size_t i) {
  if (i == 0 || i + 1 >= y.size()) return {t[i], y[i]};
  const double a = y[i - 1], b = y[i], c = y[i + 1], den = a - 2. * b + c;
  if (den == 0.) return {t[i], b};
  const double s = 0.5 * (a - c) / den;  // offset in samples, |s| <= 1/2 at an extreme
  return {t[i] + s * (t[i + 1] - t[i]), b - 0.25 * (a - c) * s};
}

/// One run of the tank: the series, the budget and how it ended.
struct Run {
  std::vector<double> t, amp, kin;         // samples
  std::vector<std::string> terms;          // the terms' names, as term_power lists them
  std::vector<double> work;                // each term's power integrated over the run [J/m]
  std::vector<std::array<double, kRegions>> work_by_region;  // the same over each region (`regions`)
  Energy e_start, e_end;
  double e_removed = 0.;                   // energy of particles removed ([checks] escape = "remove")
  double t_end = 0., ct = 0., ct_power = 0.;  // CT [s], of which the terms' power tallies
  long steps = 0;
  std::size_t fluid = 0, particles = 0;
  std::string outcome = "ok";
};

Run run_tank(const scene::Scene& c, double amplitude, double end, double sample_every, int power_every,
             const ModeFit& fit) {
  Run r;
  const auto t0 = std::chrono::steady_clock::now();
  Particles P = tank(c, amplitude);
  r.particles = P.size();
  for (std::size_t i = 0; i < P.size(); ++i) r.fluid += P.kind[i] == Kind::fluid ? 1 : 0;
  Solver S(c, std::move(P));
  const auto samples = static_cast<std::size_t>(std::lround(end / sample_every));
  for (auto* v : {&r.t, &r.amp, &r.kin}) v->reserve(samples + 1);

  auto sample = [&] {
    r.t.push_back(S.time());
    r.amp.push_back(fit.amplitude(S.particles()));
    r.kin.push_back(energy(S.particles(), S.eos(), S.gravity()).kinetic);
  };
  // The terms' powers, integrated by the trapezoid rule between calls, in
  // total and by region of the tank (each particle's, where it is now).
  std::vector<std::uint8_t> region;
  const double support = 2. * c.h(), wavenumber = fit.k();
  auto regions = [&] {
    const Particles& Q = S.particles();
    const double A = r.amp.empty() ? fit.amplitude(Q) : r.amp.back();  // the last sample's (200 a period)
    region.resize(Q.size());
    for (std::size_t i = 0; i < Q.size(); ++i) {
      const double x = Q.x[i], y = Q.y[i];
      region[i] = x < support || x > kLength - support                  ? kSideWalls
                  : y > kDepth + A * std::cos(wavenumber * x) - support ? kSurface
                  : y < support                                          ? kBed
                                                                         : kBulk;
    }
    return region.data();
  };
  const auto& w0 = S.term_power(regions());
  for (const TermPower& w : w0) {
    r.terms.emplace_back(w.name);
    r.work.push_back(0.);
    r.work_by_region.push_back({});
  }
  std::vector<TermPower> last(w0.begin(), w0.end());
  double t_last = S.time();
  auto integrate = [&] {
    const auto tick = std::chrono::steady_clock::now();
    const auto& w = S.term_power(regions());
    const double dt = S.time() - t_last;
    for (std::size_t k = 0; k < w.size(); ++k) {
      r.work[k] += 0.5 * dt * (last[k].watts_per_m + w[k].watts_per_m);
      for (int g = 0; g < kRegions; ++g)
        r.work_by_region[k][g] += 0.5 * dt * (last[k].by_region[g] + w[k].by_region[g]);
      last[k] = w[k];
    }
    t_last = S.time();
    r.ct_power += std::chrono::duration<double>(std::chrono::steady_clock::now() - tick).count();
  };

  r.e_start = energy(S.particles(), S.eos(), S.gravity());
  sample();
  try {
    long since = 0;
    for (std::size_t n = 1; n <= samples; ++n) {
      const double ts = static_cast<double>(n) * sample_every;
      while (S.time() < ts) {
        S.step(ts);
        if (++since == power_every) {
          integrate();
          since = 0;
        }
      }
      sample();
    }
  } catch (const Blowup& e) {
    r.outcome = std::string("stopped by a check: ") + e.what();
  } catch (const std::exception& e) {
    r.outcome = std::string("stopped: ") + e.what();
  }
  if (S.time() > t_last) integrate();
  r.e_end = energy(S.particles(), S.eos(), S.gravity());
  r.e_removed = S.removed_energy();
  r.t_end = S.time();
  r.steps = S.steps();
  r.ct = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// The extremes of the mode amplitude: the largest |A| between consecutive
/// sign changes of A that lie at least T/4 apart (a half period is T/2;
/// noise about a zero crossing makes short stretches), those under 0.02 of
/// the largest left out; not the set-up's own (the stretch from t = 0 to the
/// first sign change) nor the stretch the run ends in.
std::vector<Extreme> mode_extremes(const Run& r, double T) {
  std::vector<Extreme> ext;
  double top = 0.;
  for (double a : r.amp) top = std::max(top, std::abs(a));
  std::size_t best = 0, start = 0;
  bool first = true;
  for (std::size_t i = 1; i <= r.amp.size(); ++i) {
    const bool ends = i == r.amp.size() || (r.amp[i] > 0.) != (r.amp[i - 1] > 0.);
    if (!ends) {
      if (std::abs(r.amp[i]) > std::abs(r.amp[best])) best = i;
      continue;
    }
    if (i < r.amp.size() && r.t[i] - r.t[start] < 0.25 * T) {  // noise: the stretch goes on
      if (std::abs(r.amp[i]) > std::abs(r.amp[best])) best = i;
      continue;
    }
    const bool set_up = first;
    first = false;
    if (!set_up && i < r.amp.size() && std::abs(r.amp[best]) > 0.02 * top) {
      Extreme e = refine(r.t, r.amp, best);
      e.y = std::abs(e.y);
      ext.push_back(e);
    }
    best = start = i;
  }
  return ext;
}

/// The kinetic energy's peaks: the largest between consecutive mode extremes
/// (from t = 0 to the first, and after the last when the peak is not the
/// run's last sample).
std::vector<Extreme> kinetic_peaks(const Run& r, const std::vector<Extreme>& ext) {
  std::vector<Extreme> peaks;
  double from = 0.;
  for (std::size_t j = 0; j <= ext.size(); ++j) {
    const double to = j < ext.size() ? ext[j].t : std::numeric_limits<double>::infinity();
    std::size_t best = 0;
    bool any = false;
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      if (r.t[i] <= from || r.t[i] >= to) continue;
      if (!any || r.kin[i] > r.kin[best]) best = i;
      any = true;
    }
    if (any && (j < ext.size() || best + 1 < r.t.size())) peaks.push_back(refine(r.t, r.kin, best));
    if (j < ext.size()) from = ext[j].t;
  }
  return peaks;
}

struct Losses {
  double ke = NAN;        ///< from the first and last kinetic-energy peak
  double mode = NAN;      ///< from the envelope fit of the mode's extremes
  double mode_ends = NAN; ///< from the first and last extreme
  double period = NAN;    ///< measured: twice the mean spacing of the extremes [s]
  std::size_t n_peaks = 0, n_ext = 0;
};

Losses losses(const Run& r, double T) {
  Losses L;
  const auto ext = mode_extremes(r, T);
  const auto peaks = kinetic_peaks(r, ext);
  L.n_ext = ext.size();
  L.n_peaks = peaks.size();
  if (peaks.size() >= 3) {
    const double span = 0.5 * static_cast<double>(peaks.size() - 1);
    L.ke = 1. - std::pow(peaks.back().y / peaks.front().y, 1. / span);
  }
  if (ext.size() >= 3) {
    const double span = 0.5 * static_cast<double>(ext.size() - 1);
    L.mode_ends = 1. - std::pow(ext.back().y / ext.front().y, 2. / span);
    L.period = 2. * (ext.back().t - ext.front().t) / static_cast<double>(ext.size() - 1);
    double st = 0., sl = 0., stt = 0., stl = 0.;
    for (const Extreme& e : ext) {
      const double l = std::log(e.y);
      st += e.t;
      sl += l;
      stt += e.t * e.t;
      stl += e.t * l;
    }
    const double n = static_cast<double>(ext.size());
    const double slope = (n * stl - st * sl) / (n * stt - st * st);
    L.mode = 1. - std::exp(2. * slope * T);  // energy ~ A^2
  }
  return L;
}

void print_budget(const char* what, const Run& r, double e_wave) {
  std::printf("  energy budget of the %s run over %.4f s [J/m] (fraction of the wave's energy %.4f J/m):\n", what,
              r.t_end, e_wave);
  double pair_work = 0., gravity_work = 0., exchange = 0.;
  std::printf("    %-22s %12s  %10s   by region: side walls / surface / bed / bulk (within 2h of each; the walls first)\n",
              "", "[J/m]", "");
  for (std::size_t k = 0; k < r.terms.size(); ++k) {
    const auto& g = r.work_by_region[k];
    std::printf("    %-22s %+12.5e  (%+.3e)   %+.3e / %+.3e / %+.3e / %+.3e\n", r.terms[k].c_str(), r.work[k],
                r.work[k] / e_wave, g[kSideWalls], g[kSurface], g[kBed], g[kBulk]);
    if (r.terms[k] == "gravity") gravity_work += r.work[k];
    else pair_work += r.work[k];
    if (r.terms[k] == "continuity" || r.terms[k] == "pressure") exchange += r.work[k];
  }
  const double dk = r.e_end.kinetic - r.e_start.kinetic, dp = r.e_end.potential - r.e_start.potential,
               de = r.e_end.elastic - r.e_start.elastic;
  const double dtot = r.e_end.total() + r.e_removed - r.e_start.total();
  std::printf("    %-22s %+12.5e  (%+.3e)\n", "continuity + pressure", exchange, exchange / e_wave);
  std::printf("    change: kinetic %+.5e, potential %+.5e, elastic %+.5e, total %+.5e J/m%s\n", dk, dp, de, dtot,
              r.e_removed != 0. ? " (removed particles' energy counted)" : "");
  std::printf("    closure: total change - work of the pair terms = %+.3e J/m (%+.3e of the wave's energy); "
              "gravity's work + potential change = %+.3e J/m\n",
              dtot - pair_work, (dtot - pair_work) / e_wave, gravity_work + dp);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The SPH scheme's energy loss on a standing wave (the first mode of a closed tank).",
               "standing_wave"};
  std::string scene_path = std::string(IMPACT_SOURCE_DIR) + "/scenes/dambreak-lobovsky.toml";
  int periods = 5, power_every = 10;
  double h_over_d0 = 0.;
  std::string kernel;
  std::vector<std::string> sets;
  bool still = false;
  std::string series;
  app.add_option("--scene", scene_path, "Scene file whose scheme runs (default: scenes/dambreak-lobovsky.toml, the long-time scheme)")
      ->type_name("FILE");
  app.add_option("--periods", periods, "Wave periods to run (default 5)")->check(CLI::Range(1, 1000));
  app.add_option("--h-over-d0", h_over_d0, "[sph] h_over_d0 (default: the scene's)")->check(CLI::PositiveNumber);
  app.add_option("--kernel", kernel, "[sph] kernel (default: the scene's)")
      ->check(CLI::IsMember({"cubic_spline", "wendland"}));
  app.add_option("--set", sets, "Override one scene key (value in TOML syntax); repeatable")
      ->type_name("table.key=value")
      ->allow_extra_args(false);
  app.add_flag("--still", still, "Also run the still tank (a = 0, the same scheme and duration)");
  app.add_option("--power-every", power_every, "Steps between the terms' power tallies (default 10)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--series", series, "Write the sampled series (t, mode amplitude, kinetic energy) to FILE (CSV)")
      ->type_name("FILE");
  CLI11_PARSE(app, argc, argv);

  // Stage 1: the scheme. The scene's own first (its c0 and depth), then the
  // tank's geometry over it, then the command line's keys.
  std::vector<std::string> user;
  if (h_over_d0 > 0.) user.push_back("sph.h_over_d0=" + std::to_string(h_over_d0));
  if (!kernel.empty()) user.push_back("sph.kernel=\"" + kernel + "\"");
  user.insert(user.end(), sets.begin(), sets.end());
  scene::Scene c;
  double c0 = 0.;
  const double k = std::numbers::pi / kLength;
  try {
    const scene::Scene own = scene::load(scene_path, user);
    const double g = own.fluid.g;
    c0 = own.fluid.c0 * std::sqrt(kDepth / own.geometry.h0);  // the same c0 / sqrt(g h)
    const double omega = std::sqrt(g * k * std::tanh(k * kDepth)), T = 2. * std::numbers::pi / omega;
    const double u_wave = kAmplitude * g * k / omega;  // the orbital speed scale (shifting, dt estimate)
    auto num = [](double v) { return fmt::format("{:.17g}", v); };
    std::vector<std::string> all = {"geometry.h0=" + num(kDepth),  "geometry.L=" + num(kLength),
                                    "geometry.height=" + num(2. * kDepth), "geometry.v0=" + num(u_wave),
                                    "geometry.back=\"wall\"",       "physics.inflow=false",
                                    "sph.d0=" + num(kD0),            "probes.gauges=[]",
                                    "run.snapshot_times=[]",         "run.end_time=" + num(periods * T)};
    all.insert(all.end(), user.begin(), user.end());
    all.push_back("fluid.c0=" + num(c0));
    c = scene::load(scene_path, all);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "standing_wave: %s\n", e.what());
    return 2;
  }
  const double g = c.fluid.g, nu = c.fluid.nu;
  const double omega = std::sqrt(g * k * std::tanh(k * kDepth)), T = 2. * std::numbers::pi / omega;
  const double end = periods * T;
  const double e_wave = 0.25 * c.fluid.rho0 * g * kAmplitude * kAmplitude * kLength;
  const ModeFit fit(k, 2. * c.sph.d0);

  const char* kname = scene::to_string(c.sph.kernel);
  std::printf("standing wave: tank %.2f m, depth H %.2f m, amplitude %.3f m, d0 %.4f m (H/d0 %.0f); "
              "period %.4f s; wave energy %.4f J/m\n",
              kLength, kDepth, kAmplitude, c.sph.d0, kDepth / c.sph.d0, T, e_wave);
  std::printf("scheme: %s (%s) with the tank's geometry; c0 %.2f m/s = %.2f sqrt(g H); gamma %g; nu %.2e; "
              "kernel %s; h/d0 %.3f; xi %g; diffusion %s%s; front %s (eta %g); boundary %s; lj %s (D %g); "
              "shifting %s; cfl %g\n",
              c.name.c_str(), scene_path.c_str(), c.fluid.c0, c.fluid.c0 / std::sqrt(g * kDepth), c.fluid.gamma, nu,
              kname, c.sph.h_over_d0, c.sph.xi, c.physics.density_diffusion ? "on" : "off",
              c.sph.diffusion_hydrostatic ? " (hydrostatic)" : "", scene::to_string(c.sph.front), c.sph.riemann_eta,
              scene::to_string(c.sph.boundary), c.physics.lennard_jones ? "on" : "off", c.sph.lj_D,
              c.physics.shifting ? scene::to_string(c.sph.shifting_scope) : "off", c.sph.cfl);
  std::printf("physical loss per period (Lamb, 4 nu k^2 T): %.2e = %.4f %%\n", 4. * nu * k * k * T,
              100. * 4. * nu * k * k * T);

  // Stage 2: the wave, and the still tank beside it.
  const double every = T / kSamplesPerPeriod;
  const Run wave = run_tank(c, kAmplitude, end, every, power_every, fit);
  const Losses L = losses(wave, T);
  std::printf("%-6s %-12s %6s %8s %9s %16s %16s %10s %10s %8s %7s  %s\n", "run", "kernel", "h/d0", "periods",
              "peaks", "loss/T KE peaks", "loss/T mode fit", "(ends)", "period", "steps", "CT [s]", "outcome");
  std::printf("%-6s %-12s %6.3f %8.3f %4zu/%-4zu %15.4f%% %15.4f%% %9.4f%% %10.4f %8ld %7.1f  %s\n", "wave", kname,
              c.sph.h_over_d0, wave.t_end / T, L.n_peaks, L.n_ext, 100. * L.ke, 100. * L.mode, 100. * L.mode_ends,
              L.period, wave.steps, wave.ct, wave.outcome.c_str());
  Run calm;
  if (still) calm = run_tank(c, 0., end, every, power_every, fit);
  if (!series.empty()) {
    std::FILE* f = std::fopen(series.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "standing_wave: cannot write %s\n", series.c_str());
      return 1;
    }
    std::fprintf(f, "t,amplitude,kinetic%s\n", still ? ",still_amplitude,still_kinetic" : "");
    for (std::size_t i = 0; i < wave.t.size(); ++i) {
      std::fprintf(f, "%.9g,%.9g,%.9g", wave.t[i], wave.amp[i], wave.kin[i]);
      if (still && i < calm.t.size()) std::fprintf(f, ",%.9g,%.9g", calm.amp[i], calm.kin[i]);
      std::fprintf(f, "\n");
    }
    std::fclose(f);
  }
  if (still) {
    double top = 0.;
    for (double e : calm.kin) top = std::max(top, e);
    double amp = 0.;
    for (double a : calm.amp) amp = std::max(amp, std::abs(a));
    std::printf("%-6s %-12s %6.3f %8.3f  peak KE %.3e J/m = %.3e of the wave's energy (target < 1e-3); "
                "largest |A| %.2e m; %ld steps, CT %.1f s  %s\n",
                "still", kname, c.sph.h_over_d0, calm.t_end / T, top, top / e_wave, amp, calm.steps, calm.ct,
                calm.outcome.c_str());
    print_budget("wave", wave, e_wave);
    print_budget("still", calm, e_wave);
    // The still tank's settling (its lattice is not the discrete equilibrium)
    // is in the wave run too: the difference is the wave's own.
    if (calm.terms == wave.terms) {
      std::printf("  the wave's own budget (wave run - still run) [J/m]:\n");
      for (std::size_t j = 0; j < wave.terms.size(); ++j) {
        const double d = wave.work[j] - calm.work[j];
        std::printf("    %-22s %+12.5e  (%+.3e)\n", wave.terms[j].c_str(), d, d / e_wave);
      }
      const double dt_wave = wave.e_end.total() + wave.e_removed - wave.e_start.total();
      const double dt_calm = calm.e_end.total() + calm.e_removed - calm.e_start.total();
      std::printf("    total energy change   %+12.5e  (%+.3e)\n", dt_wave - dt_calm, (dt_wave - dt_calm) / e_wave);
    }
  } else {
    print_budget("wave", wave, e_wave);
  }
  std::printf("particles: %zu (%zu fluid); the terms' power every %d steps (%.1f s of the wave run's CT)\n",
              wave.particles, wave.fluid, power_every, wave.ct_power);
  std::printf("loss per period: %.4f %%\n", 100. * L.ke);
  return 0;
}

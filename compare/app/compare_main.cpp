/// \file compare_main.cpp
/// \brief `compare metrics SCENE --sph RUN.h5`: the very-short-term figures of
///        one SPH run against the analytic references.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "impact/compare/record.hpp"
#include "impact/compare/reference.hpp"
#include "impact/scene/scene.hpp"

namespace {

void usage(std::FILE* f) {
  std::fprintf(f, "usage: compare metrics SCENE.toml --sph RUN.h5\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace impact;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() < 4 || args[0] != "metrics" || args[2] != "--sph") {
    usage(stderr);
    return 2;
  }
  try {
    const scene::Scene s = scene::load(args[1]);
    const compare::Record r = compare::read_sph(args[3]);
    const double pJ = compare::joukowsky(s.fluid.rho0, s.fluid.c0, s.geometry.v0);
    const double tA = s.acoustic_time();
    const auto shock = compare::tait_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0, s.fluid.gamma);
    std::printf("run        %s (%s)\n", r.source.c_str(), r.settings.c_str());
    std::printf("CT         %.2f s, %ld steps\n", r.ct_s, r.steps);
    std::printf("p_J        %.4g Pa; Tait plateau %.4g Pa (%+.2f %%)\n", pJ, shock.p,
                100. * (shock.p / pJ - 1.));
    for (double ts : {3e-4, 5e-4}) {
      const double p = compare::at(r.t, r.p_max, ts);
      std::printf("peak       ST %.1e s: %.4g Pa = %.4f p_J at (%.4f, %.4f)\n", ts, p, p / pJ,
                  compare::at(r.t, r.p_max_x, ts), compare::at(r.t, r.p_max_y, ts));
    }
    double pm = -1e300, tm = 0.;
    for (std::size_t i = 0; i < r.t.size(); ++i)
      if (r.p_max[i] > pm) { pm = r.p_max[i]; tm = r.t[i]; }
    std::printf("peak       max over the run: %.4f p_J at ST %.4g s\n", pm / pJ, tm);
    const double yb = r.heights.at(0);
    auto ac = [&](double t) { return compare::acoustic_wall_pressure(yb, t, s.geometry.h0, s.fluid.c0, pJ); };
    const auto pl = compare::window_error(r.t, r.probe[0], ac, 0.1 * tA, 0.9 * tA, pJ);
    const auto rl = compare::window_error(r.t, r.probe[0], ac, 1.05 * tA, 1.4 * tA, pJ);
    const auto all = compare::window_error(r.t, r.probe[0], ac, 0., std::min(1e-3, 2. * s.geometry.L / s.fluid.c0), pJ);
    std::printf("bed probe  y = %.3f m: plateau RMS %.2f %% (peak %.2f %%), relief RMS %.2f %% (peak %.2f %%), 0-1 ms RMS %.2f %%\n",
                yb, 100. * pl.rms_rel, 100. * pl.peak_rel, 100. * rl.rms_rel, 100. * rl.peak_rel, 100. * all.rms_rel);
    for (const auto& sn : r.snapshots) {
      const double xf = s.geometry.L - 1.05 * s.fluid.c0 * sn.t - 0.1;  // ahead of the smeared front
      double mx = 0., s2 = 0.;
      int n = 0;
      for (std::size_t i = 0; i < sn.x.size(); ++i) {
        if (sn.type[i] != 0 || sn.x[i] < 0.5 || sn.x[i] > xf) continue;
        const double ph = s.physics.gravity ? s.fluid.rho0 * s.fluid.g * std::max(0., s.geometry.h0 - sn.y[i]) : 0.;
        const double d = sn.p[i] - ph;
        mx = std::max(mx, std::abs(d));
        s2 += d * d;
        ++n;
      }
      if (n) std::printf("noise      ST %.1e s, 0.5 < x < %.2f m: max %.3f %% p_J, RMS %.3f %% p_J (%d particles)\n",
                         sn.t, xf, 100. * mx / pJ, 100. * std::sqrt(s2 / n) / pJ, n);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare: %s\n", e.what());
    return 1;
  }
}

/// \file standing_wave.cpp
/// \brief The numerical energy loss of the SPH scheme: a linear standing wave
///        (the first mode of a closed tank, free-slip walls) and the decay of
///        its amplitude per period, for the paper's scheme and the options
///        that change its dissipation. The viscous theory (Lamb: the wave
///        energy decays as exp(-4 nu k^2 t)) gives a loss per period of
///        4 nu k^2 T, 4e-5 for water: the rest is the scheme's.
///
///   standing_wave [periods [first]]   (one row per scheme variant, from variant `first` on)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "impact/scene/scene.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/observables.hpp"
#include "impact/sph/solver.hpp"

using namespace impact;
using namespace impact::sph;

namespace {

constexpr double kLength = 1.0, kDepth = 0.5, kAmplitude = 0.02, kD0 = 0.01;

struct Variant {
  const char* name;
  bool hydrostatic_diffusion;
  scene::Front front;
  bool shift_all = false;  ///< [physics] shifting with [sph] shifting_scope = "all"
  bool no_tension = false;  ///< [physics] pressure_floor at p_vapour = p_atm: no pressure below 0 gauge
  scene::SmoothingKernel kernel = scene::SmoothingKernel::cubic_spline;
};

/// The tank: water 0 <= x <= kLength under the surface H + a cos(k x) at
/// rest with its hydrostatic pressure below that surface; bed and two walls.
Particles tank(const scene::Scene& c) {
  const double rho0 = c.fluid.rho0, g = c.fluid.g, k = std::numbers::pi / kLength, d0 = c.sph.d0;
  const Tait eos(rho0, c.fluid.c0, c.fluid.gamma);
  Particles P;
  const int nx = static_cast<int>(std::lround(kLength / d0));
  for (int i = 0; i < nx; ++i) {
    const double x = (i + 0.5) * d0, eta = kDepth + kAmplitude * std::cos(k * x);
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

}  // namespace

int main(int argc, char** argv) {
  const int periods = argc > 1 ? std::atoi(argv[1]) : 5;
  const double g = 9.81, k = std::numbers::pi / kLength;
  const double omega = std::sqrt(g * k * std::tanh(k * kDepth)), T = 2. * std::numbers::pi / omega;
  const double nu = 1e-6;
  std::printf("standing wave: tank %.2f m, depth %.2f m, amplitude %.3f m, d0 %.3f m; period %.4f s; "
              "viscous loss per period 4 nu k^2 T = %.2e\n",
              kLength, kDepth, kAmplitude, kD0, T, 4. * nu * k * k * T);
  std::printf("%-48s %10s %12s %14s %8s\n", "variant", "periods", "amplitude", "energy loss", "CT [s]");
  const Variant variants[] = {
      {"paper (xi = 0.1, front none)", false, scene::Front::none},
      {"+ hydrostatic diffusion", true, scene::Front::none},
      {"+ Riemann front", false, scene::Front::riemann},
      {"+ both (the long-term scenes')", true, scene::Front::riemann},
      {"+ shifting of every particle", false, scene::Front::none, true},
      {"+ shifting of every particle, hydrostatic diff.", true, scene::Front::none, true},
      {"+ no pressure below 0 gauge", false, scene::Front::none, false, true},
      {"+ no pressure below 0, shifting of every particle", false, scene::Front::none, true, true},
      {"Wendland kernel (front none)", false, scene::Front::none, false, false, scene::SmoothingKernel::wendland},
      {"Wendland kernel + hydrostatic diffusion", true, scene::Front::none, false, false, scene::SmoothingKernel::wendland},
      {"Wendland kernel + Riemann front", false, scene::Front::riemann, false, false, scene::SmoothingKernel::wendland},
  };
  // standing_wave PERIODS FIRST: the variants from FIRST on (0-based)
  const int first = argc > 2 ? std::atoi(argv[2]) : 0;
  for (int iv = first; iv < static_cast<int>(std::size(variants)); ++iv) {
    const Variant& v = variants[iv];
    scene::Scene c;
    c.geometry.h0 = kDepth;
    c.geometry.v0 = 0.1;  // sets only the shifting and dt estimates
    c.geometry.L = kLength;
    c.geometry.height = 2. * kDepth;
    c.sph.d0 = kD0;
    c.fluid.c0 = 10. * std::sqrt(g * kDepth);
    c.fluid.g = g;
    c.fluid.nu = nu;
    c.physics.gravity = c.physics.viscosity = c.physics.density_diffusion = c.physics.lennard_jones = true;
    c.sph.lj_D = 5. * g * kDepth;
    c.sph.diffusion_hydrostatic = v.hydrostatic_diffusion;
    c.sph.front = v.front;
    c.sph.kernel = v.kernel;
    c.sph.riemann_eta = 1000.;
    c.physics.shifting = v.shift_all;
    c.physics.pressure_floor = v.no_tension;
    c.fluid.p_vapour = c.fluid.p_atm;
    c.sph.shifting_scope = scene::ShiftingScope::all;
    Solver S(c, tank(c));
    // The surface at x = L/10 (cos = 0.95): its extremes, half a period apart.
    const double xg = 0.1 * kLength, scale = std::cos(k * xg);
    std::vector<double> extremes;
    double prev = 0., prev2 = 0.;
    const double every = T / 200.;
    std::string outcome = "ok";
    const auto t0 = std::chrono::steady_clock::now();
    try {
      for (int n = 1; n * every <= periods * T + 1e-12; ++n) {
        while (S.time() < n * every - 1e-12) S.step(n * every);
        const double e = (depth_at(S.particles(), xg, 2. * kD0) - kDepth) / scale;
        // a crest or a trough (not the noise about a zero crossing)
        if (n >= 2 && std::abs(prev) >= std::abs(prev2) && std::abs(prev) > std::abs(e) &&
            std::abs(prev) > 0.3 * kAmplitude)
          extremes.push_back(std::abs(prev));
        prev2 = prev;
        prev = e;
      }
    } catch (const std::exception& ex) {
      outcome = std::string("stopped: ") + ex.what();
    }
    const double ct = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // energy ~ amplitude^2; the loss per period from the first and last extreme
    double loss = NAN, last = NAN;
    const double span = 0.5 * static_cast<double>(extremes.size() - 1);  // periods between first and last
    if (extremes.size() >= 3) {
      last = extremes.back();
      loss = 1. - std::pow(extremes.back() / extremes.front(), 2. / span);
    }
    std::printf("%-48s %10.2f %12.4g %13.3g%% %8.1f  %s\n", v.name, S.time() / T, last, 100. * loss, ct,
                outcome.c_str());
  }
  return 0;
}

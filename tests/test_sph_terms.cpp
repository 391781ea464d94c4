/// \file test_sph_terms.cpp
/// \brief The SPH terms one at a time against what they must do: the
///        hydrostatic correction of the diffusion cancels a still layer, the
///        Riemann dissipation only takes energy, the Lennard-Jones force
///        matches its closed form; and results do not depend on how the
///        arrays are ordered or how many threads run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "impact/scene/scene.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/integrator.hpp"
#include "impact/sph/observables.hpp"
#include "impact/sph/solver.hpp"

using namespace impact;
using namespace impact::sph;

namespace {

/// A scene with no optional term, for hand-built particle sets.
scene::Scene bare(double d0, double c0) {
  scene::Scene s;
  s.source = "test_sph_terms.cpp";
  s.probes.heights = {0.};  // a scene the solver validates
  s.sph.d0 = d0;
  s.fluid.c0 = c0;
  s.sph.threads = 1;
  return s;
}

/// A free block of still water, H deep, whose log-density follows the
/// hydrostatic law the diffusion term models: log rho = log rho0 + g (H - y) / c0^2.
Particles still_block(double W, double H, double d0, double c0, double g) {
  Particles P;
  const Tait eos(1000., c0, 7.);
  add_fluid_block(P, 0., W, 0., H, d0, 0., 0., eos, [](double) { return 0.; });
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.log_rho[i] = std::log(1000.) + g * (H - P.y[i]) / (c0 * c0);
    P.rho[i] = std::exp(P.log_rho[i]);
  }
  return P;
}

}  // namespace

// With the hydrostatic correction each pair's density difference is exactly
// the one the term removes, so the rate vanishes everywhere, the free surface
// and the block's edges included; without it the truncated support at the
// edges leaves a rate. The old sign (adding the difference) doubles it.
TEST(DensityDiffusion, HydrostaticCorrectionCancelsAStillLayer) {
  const double d0 = 0.01, c0 = 30., g = 9.81;
  auto rates_of = [&](bool corrected) {
    auto s = bare(d0, c0);
    s.physics.gravity = true;
    s.physics.density_diffusion = true;
    s.sph.diffusion_hydrostatic = corrected;
    Solver S(s, still_block(0.3, 0.2, d0, c0, g));
    const Rates& r = S.compute_rates_now();
    double worst = 0.;
    for (std::size_t i = 0; i < r.size(); ++i) worst = std::max(worst, std::abs(r[i].dlr));
    return worst;
  };
  const double plain = rates_of(false), corrected = rates_of(true);
  // Scale of the plain term at the surface: xi h c0 (g / c0^2) / h, order 1e-2 1/s here.
  EXPECT_GT(plain, 1e-3) << "the uncorrected term must see the hydrostatic difference";
  EXPECT_LT(corrected, 1e-10 * plain) << "plain " << plain << " 1/s, corrected " << corrected;
}

// Two slabs driven into each other, no gravity, viscosity or diffusion: with
// the Riemann dissipation the total (kinetic + elastic) energy falls at every
// step and the collision loses a clear share of it.
TEST(RiemannDissipation, EnergyNeverRisesInAnIsolatedCompression) {
  auto s = bare(0.01, 20.);
  s.sph.front = scene::Front::riemann;
  s.sph.riemann_eta = 1000.;
  const Tait eos(1000., 20., 7.);
  Particles P;
  auto zero = [](double) { return 0.; };
  add_fluid_block(P, 0., 0.2, 0., 0.2, 0.01, +1., 0., eos, zero);
  add_fluid_block(P, 0.2, 0.4, 0., 0.2, 0.01, -1., 0., eos, zero);
  Solver S(s, P);
  double e = energy(S.particles(), S.eos(), 0.).total();
  const double e0 = e;
  int rises = 0;
  // To a quarter of the slabs' acoustic time 0.2 m / c0, while the pressure
  // front runs through them (before they rebound into tension).
  const double t_end = 0.0025;
  while (S.time() < t_end) {
    S.step(t_end);
    const double en = energy(S.particles(), S.eos(), 0.).total();
    if (en > e * (1. + 1e-12)) ++rises;
    e = en;
  }
  EXPECT_EQ(rises, 0) << "energy rose in " << rises << " of " << S.steps() << " steps";
  EXPECT_LT(e, 0.95 * e0) << "the collision dissipated only " << 1. - e / e0;
  std::printf("energy after the collision: %.4f of the start with the Riemann term\n", e / e0);
  // The same collision without the term keeps its energy far better.
  auto s2 = s;
  s2.sph.front = scene::Front::none;
  Solver T(s2, P);
  while (T.time() < t_end) T.step(t_end);
  const double e_none = energy(T.particles(), T.eos(), 0.).total();
  EXPECT_GT(e_none, e) << "without the term the energy ends at " << e_none / e0 << " of the start";
  std::printf("energy after the collision: %.4f of the start without it\n", e_none / e0);
}

// One fluid particle at rest at rho0 (no pressure) beside one boundary
// particle: its acceleration is eq. (9) in closed form, D ((d0/r)^12 -
// (d0/r)^6) r / r^2, and nothing from d0 on.
TEST(LennardJones, AccelerationIsTheClosedForm) {
  const double d0 = 0.01, D = 24.525;
  for (double q : {0.5, 0.8, 0.95, 1.05}) {
    auto s = bare(d0, 100.);
    s.physics.lennard_jones = true;
    s.sph.lj_D = D;
    Particles P;
    const double r = q * d0;
    P.add(Kind::wall, 0., 0., 0., 0., 1000., 0.1, -1., 0.);
    P.add(Kind::fluid, -r, 0., 0., 0., 1000., 0.1);
    Solver S(s, P);
    const Rates& rt = S.compute_rates_now();
    const auto& Q = S.particles();
    const std::size_t f = Q.kind[0] == Kind::fluid ? 0 : 1;
    const double expect = r < d0 ? D * (std::pow(d0 / r, 12) - std::pow(d0 / r, 6)) / r : 0.;
    // x_fluid - x_wall = -r: the force pushes the fluid to -x.
    // Beside it only the round-off pressure of exp(log rho0) (~1e-10 Pa) acts.
    EXPECT_NEAR(rt[f].ax, -expect, 1e-9 + 1e-12 * std::abs(expect)) << "r = " << q << " d0";
    EXPECT_NEAR(rt[f].ay, 0., 1e-9);
  }
}

namespace {

/// The paper scene coarse, run for `steps` steps; state keyed by particle id.
std::map<std::uint32_t, std::array<double, 4>> coarse_run(int threads, int reorder_every, int steps) {
  auto s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml",
                       {"sph.d0=0.02", "sph.threads=" + std::to_string(threads)});
  SolverOptions o;
  o.reorder_every = reorder_every;
  Solver S(s, build_impact(s), o);
  for (int k = 0; k < steps; ++k) S.step(1.);
  std::map<std::uint32_t, std::array<double, 4>> out;
  const auto& P = S.particles();
  for (std::size_t i = 0; i < P.size(); ++i) out[P.id[i]] = {P.x[i], P.y[i], P.u[i], P.p[i]};
  return out;
}

double max_difference(const std::map<std::uint32_t, std::array<double, 4>>& a,
                      const std::map<std::uint32_t, std::array<double, 4>>& b, int k) {
  double d = 0.;
  for (const auto& [id, v] : a) d = std::max(d, std::abs(v[k] - b.at(id)[k]));
  return d;
}

}  // namespace

// Concurrent visits share no particle and each particle's sums run in a fixed
// order, so 1 and 2 threads give the same bits.
TEST(Determinism, OneAndTwoThreadsGiveTheSameState) {
  const auto a = coarse_run(1, 0, 60), b = coarse_run(2, 0, 60);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(max_difference(a, b, k), 0.) << "field " << k;
}

// Reordering changes only the order of the sums: the states agree to
// round-off (pressure to 1e-9 of p_J after 60 steps).
TEST(Determinism, ReorderIntervalChangesOnlyRoundOff) {
  const auto a = coarse_run(2, 0, 60), b = coarse_run(2, 1, 60), c = coarse_run(2, 7, 60);
  const double pJ = 1000. * 1400. * 10.;
  EXPECT_LT(max_difference(a, b, 3), 1e-9 * pJ);
  EXPECT_LT(max_difference(a, c, 3), 1e-9 * pJ);
  EXPECT_LT(max_difference(a, b, 0), 1e-12);
  EXPECT_LT(max_difference(a, c, 2), 1e-9);
}

TEST(Integrator, LandingStep) {
  EXPECT_EQ(landing_step(1., 0.5).dt, 0.5);
  EXPECT_TRUE(landing_step(1., 0.5).lands);
  EXPECT_EQ(landing_step(1., 1.5).dt, 0.75);
  EXPECT_FALSE(landing_step(1., 1.5).lands);
  EXPECT_EQ(landing_step(1., 3.).dt, 1.);
}

// A body under constant acceleration: eq. (5) is exact for it.
TEST(Integrator, ExactForConstantAcceleration) {
  Particles P;
  P.add(Kind::fluid, 0., 0., 1., 2., 1000., 1.);
  Rates r(1);
  r[0].ax = -3.;
  r[0].ay = 0.5;
  PredictorCorrector pc(false, {}, 1);
  double t = 0.;
  const double dt = 0.1;
  for (int k = 0; k < 10; ++k) {
    pc.predict(P, r, dt);
    pc.correct(P, r, r, dt);
    t += dt;
  }
  EXPECT_NEAR(P.x[0], t - 1.5 * t * t, 1e-12);
  EXPECT_NEAR(P.y[0], 2. * t + 0.25 * t * t, 1e-12);
  EXPECT_NEAR(P.u[0], 1. - 3. * t, 1e-12);
  EXPECT_NEAR(P.v[0], 2. + 0.5 * t, 1e-12);
}

// The scene's particle count (for the memory guard) is the set-up's own.
TEST(Geometry, ParticleCountIsTheSetUps) {
  for (const char* d0 : {"0.02", "0.01", "0.005"}) {
    const auto s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml",
                               {std::string("sph.d0=") + d0});
    EXPECT_EQ(build_impact(s).size(), s.sph_particle_count()) << "d0 = " << d0;
  }
  const auto inflow = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/long-fr0.1.toml", {"sph.d0=0.05"});
  EXPECT_EQ(build_impact(inflow).size(), inflow.sph_particle_count());
}

// A tank ([geometry] back = "wall"): the column stands on the bed against a
// back wall whose face is x = 0; the bed ahead of it is dry.
TEST(Geometry, TankHasABackWallAndADryBed) {
  const auto s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml",
                             {"sph.d0=0.02", "geometry.v0=0.0", "physics.compressible=false",
                              "physics.pressure_floor=false", "geometry.column=1.0", "geometry.back=\"wall\""});
  const Particles P = build_impact(s);
  EXPECT_EQ(P.size(), s.sph_particle_count());
  const double d0 = 0.02, t = s.boundary_layers() * d0;
  std::size_t fluid = 0, back = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == Kind::fluid) {
      ++fluid;
      EXPECT_GT(P.x[i], 0.);
      EXPECT_LT(P.x[i], 1.);
      EXPECT_EQ(P.u[i], 0.);
    } else if (P.x[i] < 0.) {  // behind the back wall's face: the wall and its corner, nothing else
      EXPECT_EQ(P.kind[i], Kind::wall);
      EXPECT_GT(P.x[i], -t);
      if (P.y[i] > 0.) {
        ++back;
        EXPECT_EQ(P.nx[i], 1.);
      }
    }
  }
  EXPECT_EQ(fluid, static_cast<std::size_t>(50 * 25));
  EXPECT_EQ(back, static_cast<std::size_t>(s.boundary_layers() * 50));  // up to the domain's top, 2 h0
}

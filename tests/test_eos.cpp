/// \file test_eos.cpp
/// \brief Tait EOS round trip; compression raises density (the sign of eq. 2a).
#include <gtest/gtest.h>

#include <cmath>

#include "impact/scene/scene.hpp"
#include "impact/sph/eos.hpp"
#include "impact/sph/solver.hpp"

using namespace impact::sph;

namespace {
/// A bare scene (no optional terms) for two-particle rate checks.
impact::scene::Scene pair_config() {
  impact::scene::Scene c;
  c.source = "test_eos.cpp";
  c.probes.heights = {0.};  // a scene the solver validates
  c.sph.d0 = 0.01;
  c.sph.h_over_d0 = 1.3;
  c.fluid.c0 = 100.;
  return c;
}
}  // namespace

TEST(Eos, RoundTrip) {
  const Tait e(1000., 1400., 7.);
  for (double p : {-1e6, 0., 9.81e3, 1.4e7, 5e7}) {
    EXPECT_NEAR(e.pressure(e.density(p)), p, 1e-7 * std::max(1., std::abs(p)));
  }
  EXPECT_DOUBLE_EQ(e.pressure(1000.), 0.);
  // Whole and fractional exponents alike.
  const Tait f(1000., 1400., 7.01);
  EXPECT_NEAR(f.pressure(1010.), f.B() * (std::pow(1.01, 7.01) - 1.), 1e-9 * f.pressure(1010.));
  EXPECT_NEAR(e.pressure(1010.), e.B() * (std::pow(1.01, 7.) - 1.), 1e-9 * e.pressure(1010.));
  // Linearisation: dp/drho = c0^2 at rho0.
  EXPECT_NEAR((e.pressure(1000. + 1e-4) - e.pressure(1000. - 1e-4)) / 2e-4, 1400. * 1400., 1.);
}

TEST(Eos, ElasticEnergyIsIntegralOfPOverRhoSquared) {
  const Tait e(1000., 100., 7.);
  const double rho = 1020.;
  double s = 0.;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const double r = 1000. + (k + 0.5) * (rho - 1000.) / n;
    s += e.pressure(r) / (r * r) * (rho - 1000.) / n;
  }
  EXPECT_NEAR(e.specific_energy(rho), s, 1e-6 * s);
}

TEST(Continuity, CompressionRaisesDensity) {
  // Two fluid particles approaching each other: d(log rho)/dt > 0 for both.
  impact::scene::Scene c = pair_config();
  Particles P;
  P.add(Kind::fluid, 0.0, 0., +1., 0., 1000., 0.1);
  P.add(Kind::fluid, 0.01, 0., -1., 0., 1000., 0.1);
  Solver S(c, P);
  const Rates& rs = S.compute_rates_now();
  for (std::size_t i = 0; i < 2; ++i) EXPECT_GT(rs[i].dlr, 0.) << i;
  // Separating: density falls.
  Particles Q;
  Q.add(Kind::fluid, 0.0, 0., -1., 0., 1000., 0.1);
  Q.add(Kind::fluid, 0.01, 0., +1., 0., 1000., 0.1);
  Solver T(c, Q);
  const Rates& rt = T.compute_rates_now();
  for (std::size_t i = 0; i < 2; ++i) EXPECT_LT(rt[i].dlr, 0.) << i;
}

TEST(Momentum, PressurePushesApartAndViscosityDissipates) {
  impact::scene::Scene c = pair_config();
  // Compressed pair at rest: repel.
  Particles P;
  P.add(Kind::fluid, 0.0, 0., 0., 0., 1010., 0.1);
  P.add(Kind::fluid, 0.01, 0., 0., 0., 1010., 0.1);
  Solver S(c, P);
  const Rates& rs = S.compute_rates_now();
  // The solver may reorder particles: read positions from its own store.
  const auto& X = S.particles().x;
  EXPECT_GT((rs[0].ax - rs[1].ax) * (X[0] - X[1]), 0.);
  EXPECT_NEAR(rs[0].ax + rs[1].ax, 0., 1e-12 * std::abs(rs[0].ax));
  // Viscosity alone on an approaching pair at rho0 (p = 0): reduces the closing speed.
  c.physics.viscosity = true;
  c.fluid.nu = 1e-3;
  Particles Q;
  Q.add(Kind::fluid, 0.0, 0., +1., 0., 1000., 0.1);
  Q.add(Kind::fluid, 0.01, 0., -1., 0., 1000., 0.1);
  Solver T(c, Q);
  const Rates& rt = T.compute_rates_now();
  // The closing speed (u_i - u_j) sign(x_j - x_i) must fall.
  const auto& Y = T.particles();
  const double closing = (Y.u[0] - Y.u[1]) * (Y.x[1] - Y.x[0]);
  ASSERT_GT(closing, 0.);
  EXPECT_LT((rt[0].ax - rt[1].ax) * (Y.x[1] - Y.x[0]), 0.);
}

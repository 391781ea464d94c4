/// \file test_term_power.cpp
/// \brief Solver::term_power against what the terms must do to the energy:
///        continuity and pressure exchange kinetic and elastic energy (their
///        powers cancel pair by pair, exactly at uniform density, else up to
///        the closed-form second-order term of the V_b form of eq. 2a); the
///        viscous, Riemann (momentum and continuity) and density-diffusion
///        terms only take energy; and on each wall the powers add up to the
///        energy rate of the solver's own rates and to the energy change over
///        a short step (gravity's to minus the potential energy's).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "impact/scene/scene.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/observables.hpp"
#include "impact/sph/solver.hpp"

using namespace impact;
using namespace impact::sph;

namespace {

constexpr double kD0 = 0.01, kC0 = 50.;

scene::Scene bare() {
  scene::Scene s;
  s.source = "test_term_power.cpp";
  s.probes.heights = {0.};  // a scene the solver validates
  s.sph.d0 = kD0;
  s.fluid.c0 = kC0;
  s.fluid.nu = 1e-4;
  s.sph.threads = 1;
  return s;
}

/// A fluid lattice nx x ny, periodic in y (period ny d0), positions perturbed
/// by up to 0.1 d0, random velocities up to 1 m/s; the gauge pressure is
/// p_mean plus up to dp of noise.
Particles patch(int nx, int ny, double p_mean, double dp, unsigned seed) {
  const Tait eos(1000., kC0, 7.);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1., 1.);
  Particles P;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double rho = eos.density(p_mean + dp * unit(rng));
      P.add(Kind::fluid, (i + 0.5 + 0.1 * unit(rng)) * kD0, (j + 0.5 + 0.1 * unit(rng)) * kD0, unit(rng),
            unit(rng), rho, rho * kD0 * kD0);
    }
  return P;
}

SolverOptions periodic(int ny) {
  SolverOptions o;
  o.periodic = {true, 0., ny * kD0};
  return o;
}

std::map<std::string, double> by_name(const std::vector<TermPower>& w) {
  std::map<std::string, double> m;
  for (const TermPower& t : w) m[t.name] = t.watts_per_m;
  return m;
}

/// The continuity + pressure power the V_b form leaves, by brute force over
/// all pairs: sum_pairs m_a m_b F (v_ab . r_ab) (1/rho_b - 1/rho_a) (p_a/rho_a - p_b/rho_b).
double second_order_residual(const Solver& S, double period) {
  const Particles& P = S.particles();
  const Kernel& W = S.kernel();
  const double R = W.support();
  double sum = 0.;
  for (std::size_t a = 0; a < P.size(); ++a)
    for (std::size_t b = a + 1; b < P.size(); ++b) {
      const double rx = P.x[a] - P.x[b];
      double ry = P.y[a] - P.y[b];
      ry -= period * std::round(ry / period);
      const double r2 = rx * rx + ry * ry;
      if (r2 >= R * R || r2 == 0.) continue;
      const double r = std::sqrt(r2);
      const double F = W.F(r, 1. / r);
      const double vdotr = (P.u[a] - P.u[b]) * rx + (P.v[a] - P.v[b]) * ry;
      sum += P.mass[a] * P.mass[b] * F * vdotr * (1. / P.rho[b] - 1. / P.rho[a]) *
             (P.p[a] / P.rho[a] - P.p[b] / P.rho[b]);
    }
  return sum;
}

}  // namespace

// Uniform density, random positions and velocities: the elastic power of
// continuity is the pressure's mechanical power with the opposite sign, to
// round-off.
TEST(TermPower, ContinuityAndPressureCancelAtUniformDensity) {
  const int ny = 24;
  Solver S(bare(), patch(24, ny, 2e3, 0., 1), periodic(ny));
  const auto w = by_name(S.term_power());
  ASSERT_EQ(w.size(), 2u);  // no optional term, no gravity
  const double c = w.at("continuity"), p = w.at("pressure");
  std::printf("uniform density: continuity %.6e W/m, pressure %.6e W/m, sum %.3e\n", c, p, c + p);
  EXPECT_GT(std::abs(c), 1e-3);  // not vacuous
  EXPECT_LT(std::abs(c + p), 1e-12 * std::abs(c));
}

// Random densities: what is left is the closed-form pair sum of the V_b form,
// second order in the density differences.
TEST(TermPower, ContinuityAndPressureLeaveTheSecondOrderTerm) {
  const int ny = 24;
  Solver S(bare(), patch(24, ny, 2e3, 2e3, 2), periodic(ny));
  const auto w = by_name(S.term_power());
  const double c = w.at("continuity"), p = w.at("pressure");
  const double rest = second_order_residual(S, ny * kD0);
  std::printf("random density: continuity %.6e, pressure %.6e, sum %.6e, closed form %.6e W/m\n", c, p, c + p,
              rest);
  EXPECT_NE(rest, 0.);
  EXPECT_LT(std::abs(c + p - rest), 1e-11 * std::abs(c));
  EXPECT_LT(std::abs(rest), 1e-2 * std::abs(c));  // small: (delta rho / rho)^2 against delta rho / rho
}

// Random velocities and densities: viscosity, the Riemann dissipation, the
// density diffusion and the Riemann continuity term (both without their
// hydrostatic parts) each take energy.
TEST(TermPower, DissipativeTermsTakeEnergy) {
  const int ny = 24;
  for (unsigned seed : {3u, 4u, 5u}) {
    auto s = bare();
    s.physics.viscosity = true;
    s.physics.density_diffusion = true;
    s.sph.front = scene::Front::riemann;
    s.sph.riemann_eta = 3.;
    s.sph.riemann_continuity = true;
    for (const bool rec : {false, true}) {  // the Riemann terms on plain and on reconstructed jumps
      s.sph.riemann_reconstruction = rec;
      Solver S(s, patch(24, ny, 0., 2e3, seed), periodic(ny));
      const auto w = by_name(S.term_power());
      ASSERT_EQ(w.size(), 6u);
      for (const char* t : {"viscosity", "Riemann dissipation", "density diffusion", "Riemann continuity"}) {
        std::printf("seed %u%s: %s %.6e W/m\n", seed, rec ? ", reconstructed" : "", t, w.at(t));
        EXPECT_LT(w.at(t), 0.) << t;
      }
    }
  }
}

// A layer on a bed with every term and gravity, on each wall: the powers add up to the
// energy rate of the solver's rates, and to the energy change over a short
// step (the predictor-corrector's change against the trapezoid of the
// powers, which differ at second order in the step).
struct BudgetCase {
  scene::Boundary boundary;
  bool reconstruction;  ///< [sph] riemann_reconstruction
};

class TermPowerBudget : public ::testing::TestWithParam<BudgetCase> {
 protected:
  static constexpr double kW = 0.3, kH = 0.2, kG = 9.81, kRho0 = 1000.;

  static Solver layer(BudgetCase c) {
    auto s = bare();
    s.physics.gravity = s.physics.viscosity = s.physics.density_diffusion = s.physics.lennard_jones = true;
    s.sph.diffusion_hydrostatic = true;
    s.sph.front = scene::Front::riemann;
    s.sph.riemann_continuity = true;
    s.sph.lj_D = 5. * kG * kH;
    s.sph.boundary = c.boundary;
    s.sph.riemann_reconstruction = c.reconstruction;
    const Tait eos(kRho0, kC0, 7.);
    auto hydro = [](double y) { return y < kH ? kRho0 * kG * (kH - y) : 0.; };
    Particles P;
    add_fluid_block(P, 0., kW, 0., kH, kD0, 0., 0., eos, hydro);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1., 1.);
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.x[i] += 0.1 * kD0 * unit(rng);
      P.y[i] += 0.1 * kD0 * unit(rng);
      P.u[i] = 0.5 * unit(rng);
      P.v[i] = 0.5 * unit(rng);
      P.rho[i] = eos.density(hydro(P.y[i]) + 300. * unit(rng));
      P.log_rho[i] = std::log(P.rho[i]);
    }
    add_boundary_block(P, Kind::bed, -0.05, kW + 0.05, -3 * kD0, 0., kD0, kRho0, 0., 1., eos, hydro);
    return Solver(s, P);
  }

  /// The sum of the terms' powers; without gravity's, the rate of the total
  /// energy (gravity's work is the potential energy's loss).
  static double total(const std::vector<TermPower>& w, bool with_gravity) {
    double sum = 0.;
    for (const TermPower& t : w)
      if (with_gravity || std::string(t.name) != "gravity") sum += t.watts_per_m;
    return sum;
  }

  struct StepCheck {
    double kin_el, total;  ///< |dE/dt - trapezoid of the powers| for E_kin + E_el and for E_total [W/m]
  };

  /// One step of dt from the layer.
  static StepCheck step_check(BudgetCase c, double dt) {
    Solver S = layer(c);
    const auto& w0 = S.term_power();
    const double p0 = total(w0, true), q0 = total(w0, false);
    const Energy e0 = energy(S.particles(), S.eos(), S.gravity());
    S.step(dt);
    EXPECT_NEAR(S.time(), dt, 1e-18);
    const auto& w1 = S.term_power();
    const double p1 = total(w1, true), q1 = total(w1, false);
    const Energy e1 = energy(S.particles(), S.eos(), S.gravity());
    const double de = (e1.kinetic + e1.elastic - e0.kinetic - e0.elastic) / dt;
    const double de_total = (e1.total() - e0.total()) / dt;
    std::printf("over %.0e s: d(E_kin + E_el)/dt %.9e W/m, trapezoid %.9e; dE_total/dt %.9e, trapezoid %.9e\n",
                dt, de, 0.5 * (p0 + p1), de_total, 0.5 * (q0 + q1));
    return {std::abs(de - 0.5 * (p0 + p1)), std::abs(de_total - 0.5 * (q0 + q1))};
  }
};

TEST_P(TermPowerBudget, PowersAddUpToTheEnergyRate) {
  Solver S = layer(GetParam());
  const auto& w0 = S.term_power();
  const auto names = by_name(w0);
  ASSERT_EQ(names.size(), 8u);
  ASSERT_EQ(std::string(w0.back().name), "gravity");
  EXPECT_NE(names.at("Lennard-Jones"), 0.);  // the jitter brings fluid within d0 of the bed
  double term_scale = 0.;  // continuity and pressure nearly cancel: the tolerances scale with the terms
  for (const TermPower& t : w0) term_scale += std::abs(t.watts_per_m);
  const double p0 = total(w0, true);

  // The solver's own rates, all terms in one pass: m v . a + m (p / rho) d(log rho)/dt.
  const Rates& r = S.compute_rates_now();
  const Particles& Q = S.particles();
  double rate = 0., scale = 0.;
  for (std::size_t i = 0; i < Q.size(); ++i) {
    if (Q.kind[i] != Kind::fluid) continue;
    const double el = Q.mass[i] * S.eos().pressure(Q.rho[i]) / Q.rho[i] * r[i].dlr;
    const double mech = Q.mass[i] * (Q.u[i] * r[i].ax + Q.v[i] * r[i].ay);
    rate += mech + el;
    scale += std::abs(mech) + std::abs(el);
  }
  std::printf("%s%s: sum of term powers %.9e W/m, energy rate of the rates %.9e W/m\n",
              scene::to_string(GetParam().boundary), GetParam().reconstruction ? ", reconstructed" : "", p0, rate);
  EXPECT_LT(std::abs(p0 - rate), 1e-12 * scale);

  // A short step (the CFL step is about 6e-5 s): the energy change matches
  // the powers to second order in dt, i.e. nothing is missing from them.
  const StepCheck coarse = step_check(GetParam(), 1e-6), fine = step_check(GetParam(), 1e-7);
  EXPECT_LT(fine.kin_el, 1e-7 * term_scale);
  EXPECT_LT(fine.total, 1e-7 * term_scale);
  EXPECT_GT(coarse.kin_el / fine.kin_el, 30.);  // 100 at second order
  EXPECT_GT(coarse.total / fine.total, 30.);
}

INSTANTIATE_TEST_SUITE_P(Boundaries, TermPowerBudget,
                         ::testing::Values(BudgetCase{scene::Boundary::paper, false},
                                           BudgetCase{scene::Boundary::adami, false},
                                           BudgetCase{scene::Boundary::riemann, false},
                                           BudgetCase{scene::Boundary::riemann, true}),
                         [](const auto& p) {
                           return std::string(scene::to_string(p.param.boundary)) +
                                  (p.param.reconstruction ? "_reconstructed" : "");
                         });

// Split by region (here by particle index, four ways), each term's power is
// the sum of its regions', and a region holds what its particles do alone.
TEST(TermPower, RegionsSplitThePowers) {
  auto s = bare();
  s.physics.viscosity = true;
  s.physics.density_diffusion = true;
  s.sph.front = scene::Front::riemann;
  s.sph.riemann_continuity = true;
  const int ny = 24;
  Solver S(s, patch(24, ny, 0., 2e3, 9u), periodic(ny));
  const std::size_t n = S.particles().size();
  std::vector<std::uint8_t> region(n), only(n);
  for (std::size_t i = 0; i < n; ++i) region[i] = static_cast<std::uint8_t>(i % TermPower::kRegions);
  const std::vector<TermPower> split = S.term_power(region.data());
  for (const TermPower& t : split) {
    double sum = 0., scale = 0.;
    for (const double w : t.by_region) sum += w, scale += std::abs(w);
    EXPECT_NEAR(sum, t.watts_per_m, 1e-12 * scale) << t.name;
  }
  // region 2 alone: its particles in region 0, every other in region 1
  for (std::size_t i = 0; i < n; ++i) only[i] = region[i] == 2 ? 0 : 1;
  const std::vector<TermPower> alone = S.term_power(only.data());
  ASSERT_EQ(alone.size(), split.size());
  for (std::size_t k = 0; k < split.size(); ++k) {
    EXPECT_NEAR(alone[k].by_region[0], split[k].by_region[2], 1e-12 * std::abs(split[k].watts_per_m))
        << split[k].name;
  }
}

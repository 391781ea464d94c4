/// \file test_sph_rates.cpp
/// \brief The rate pass (`RatesVisitor`, which evaluates the pairs of a
///        particle in vectorised batches) against a brute force over every
///        pair of a random particle set, one pair at a time with the same
///        terms: the density rates, the accelerations and the time-step rate
///        of every particle, with a wall of each kind (the shared state with
///        and without the wall-only Lennard-Jones term, the Riemann wall's
///        mirrored state), at smoothing lengths that give a particle fewer
///        and more pairs than one batch holds; and the shifting's sums riding
///        on the same pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "impact/sph/cell_list.hpp"
#include "impact/sph/kernel.hpp"
#include "impact/sph/rates.hpp"
#include "impact/sph/shifting.hpp"

using namespace impact::sph;

namespace {

constexpr Real kD0 = 0.02, kRho0 = 1000., kC0 = 30., kG = 9.81;

/// A jittered lattice 1 x 0.4 m with random states; its two bottom rows are
/// a bed (normal +y), its corner columns at x = 0 corners (no normal).
struct Set {
  std::vector<Real> x, y, nx, ny;
  std::vector<Kind> kind;
  std::vector<PairSide> sides;
  std::vector<PairGrad> grads;  ///< random, for the terms that read them
};

Set random_set(unsigned seed) {
  Set s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> jitter(-0.2 * kD0, 0.2 * kD0), vel(-1., 1.), drho(-10., 10.);
  for (int iy = 0; iy < 20; ++iy) {
    for (int ix = 0; ix < 50; ++ix) {
      const bool bed = iy < 2;
      s.x.push_back((ix + 0.5) * kD0 + (bed ? 0. : jitter(rng)));
      s.y.push_back((iy + 0.5) * kD0 + (bed ? 0. : jitter(rng)));
      s.kind.push_back(bed ? Kind::bed : Kind::fluid);
      s.nx.push_back(0.);
      s.ny.push_back(bed && ix > 0 ? 1. : 0.);
      PairSide p;
      p.u = bed ? 0. : vel(rng);
      p.v = bed ? 0. : vel(rng);
      p.rho = kRho0 + drho(rng);
      p.log_rho = std::log(p.rho);
      p.inv_rho = 1. / p.rho;
      p.mass = kRho0 * kD0 * kD0;
      p.vol = p.mass / p.rho;
      p.prr = kC0 * kC0 * (p.rho - kRho0) / (p.rho * p.rho);
      s.sides.push_back(p);
      std::uniform_real_distribution<Real> grad(-1., 1.);
      const PairGrad g{static_cast<PairReal>(3e4 * grad(rng)), static_cast<PairReal>(3e4 * grad(rng)),
                       static_cast<PairReal>(20. * grad(rng)), static_cast<PairReal>(20. * grad(rng)),
                       static_cast<PairReal>(20. * grad(rng)), static_cast<PairReal>(20. * grad(rng))};
      s.grads.push_back(g);
    }
  }
  return s;
}

/// The terms of the long-time scheme and of the paper's, with coefficients
/// large enough that each one shows in the rates.
struct AllTerms {
  Continuity continuity;
  PressureGradient pressure;
  DensityDiffusion diffusion{static_cast<PairReal>(0.1 * 2. * kD0 * kC0), static_cast<PairReal>(kG / (kC0 * kC0))};
  RiemannContinuity riemann_continuity{static_cast<PairReal>(1. / kC0), static_cast<PairReal>(kRho0 * kG)};
  Viscosity viscosity{static_cast<PairReal>(19.6 * 1e-3), static_cast<PairReal>(0.01 * 4. * kD0 * kD0)};
  RiemannDissipation riemann{static_cast<PairReal>(kC0), static_cast<PairReal>(3. / kC0)};
  LennardJones lj{static_cast<PairReal>(5. * kG * 0.4), static_cast<PairReal>(kD0), 12, 6};
  RiemannContinuityLinear riemann_continuity_linear{riemann_continuity};
  RiemannDissipationLinear riemann_linear{riemann};
};

/// A term as the pass calls it: with the pair's gradients where it reads them.
template <class T>
void apply_term(const T& t, const PairSide& a, const PairSide& b, const PairGrad& ga, const PairGrad& gb,
                const PairGeom& g, PairSum& s) {
  if constexpr (reads_gradients<T>) t(a, b, ga, gb, g, s);
  else t(a, b, g, s);
}

/// Every pair {a, b} closer than the support, a < b, each term applied to it
/// as the pass applies it (the wall side mirrored from the water side where
/// the wall mirrors), summed into both particles.
template <class Wall, class... Terms>
Rates brute_force(const Set& s, const Wall& wall, const Kernel& W, const Terms&... terms) {
  const std::size_t n = s.x.size();
  Rates out(n);
  const Real r2max = W.support() * W.support();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const Real rx = s.x[a] - s.x[b], ry = s.y[a] - s.y[b], r2 = rx * rx + ry * ry;
      if (r2 >= r2max || r2 == 0.) continue;
      const bool fa = is_water(s.kind[a]), fb = is_water(s.kind[b]);
      PairSide A = s.sides[a], B = s.sides[b];
      if constexpr (Wall::mirrors) {
        if (fa && !fb) B = wall.seen_by(A, B, static_cast<std::int32_t>(b), ry);
        if (!fa && fb) A = wall.seen_by(B, A, static_cast<std::int32_t>(a), -ry);
      }
      PairGeom g;
      g.rx = static_cast<PairReal>(rx);
      g.ry = static_cast<PairReal>(ry);
      g.r2 = static_cast<PairReal>(r2);
      g.r = std::sqrt(g.r2);
      g.inv_r = PairReal(1.) / g.r;
      g.F = W.F(g.r, g.inv_r);
      g.vdotr = (A.u - B.u) * g.rx + (A.v - B.v) * g.ry;
      g.a_fluid = fa;
      g.b_fluid = fb;
      PairSum sum;
      (apply_term(terms, A, B, s.grads[a], s.grads[b], g, sum), ...);
      const Real ca = B.mass * sum.q * g.F + sum.f_a, cb = A.mass * sum.q * g.F + sum.f_b;
      const Real z = time_step_rate(g);
      out[a].dlr += sum.dlr_a;
      out[a].ax += ca * rx;
      out[a].ay += ca * ry;
      out[a].zeta = std::max(out[a].zeta, z);
      out[b].dlr += sum.dlr_b;
      out[b].ax -= cb * rx;
      out[b].ay -= cb * ry;
      out[b].zeta = std::max(out[b].zeta, z);
    }
  }
  return out;
}

/// Largest |x| of each rate over the set: the scale of the comparison.
Rate scale_of(const Rates& r) {
  Rate m;
  for (const Rate& x : r) {
    m.dlr = std::max(m.dlr, std::abs(x.dlr));
    m.ax = std::max(m.ax, std::abs(x.ax));
    m.ay = std::max(m.ay, std::abs(x.ay));
    m.zeta = std::max(m.zeta, x.zeta);
  }
  return m;
}

/// The pass over the cell list (2 threads) against the brute force, every
/// particle to 1e-11 of each rate's largest value (round-off of sums in
/// another order; a pair lost or counted twice shows at 1e-3 and more).
template <class Wall, class... Terms>
void expect_pass_is_brute_force(const Set& s, const Wall& wall, Real h_over_d0, KernelShape shape,
                                const Terms&... terms) {
  const Kernel W(h_over_d0 * kD0, shape);
  const std::size_t n = s.x.size();
  CellList cells;
  cells.build(s.x, s.y, W.support());
  Rates got(n);
  std::vector<Real> r2min(n);
  RatesVisitor v(wall, s.sides.data(), s.kind.data(), W, got, r2min.data(), NoShiftSums{}, terms...);
  v.set_gradients(s.grads.data());
  const std::uint64_t pairs = cells.for_each_pair(s.x.data(), s.y.data(), W.support(), 2, v);
  const Rates want = brute_force(s, wall, W, terms...);
  const Rate m = scale_of(want);
  ASSERT_GT(m.dlr, 0.);
  ASSERT_GT(m.ax, 0.);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(got[i].dlr, want[i].dlr, 1e-11 * m.dlr) << "particle " << i;
    EXPECT_NEAR(got[i].ax, want[i].ax, 1e-11 * m.ax) << "particle " << i;
    EXPECT_NEAR(got[i].ay, want[i].ay, 1e-11 * m.ay) << "particle " << i;
    EXPECT_NEAR(got[i].zeta, want[i].zeta, 1e-12 * m.zeta) << "particle " << i;
  }
  // pairs per particle below and above one batch, as each case means to test
  const double per_particle = static_cast<double>(pairs) / static_cast<double>(n);
  constexpr int batch = RatesVisitor<Wall, NoShiftSums, Terms...>::kBatch;
  if (h_over_d0 > 2.4) EXPECT_GT(per_particle, batch);
  else EXPECT_LT(per_particle, batch);
}

}  // namespace

// The paper's wall (shared state) with its Lennard-Jones term, which acts on
// fluid-wall pairs alone and sends them out of the batches in their turn.
TEST(RatesPass, SharedWallWithLennardJonesIsTheBruteForce) {
  const Set s = random_set(1);
  const AllTerms t;
  for (const Real h : {1.3, 2.5}) {
    SCOPED_TRACE(h);
    expect_pass_is_brute_force(s, SharedWall{}, h, KernelShape::cubic_spline, t.continuity, t.pressure,
                               t.diffusion, t.viscosity, t.riemann, t.lj);
  }
}

// Without a wall-only term every pair, fluid-wall ones too, goes through the batches.
TEST(RatesPass, SharedWallWithoutWallTermsIsTheBruteForce) {
  const Set s = random_set(2);
  const AllTerms t;
  for (const Real h : {1.3, 2.5}) {
    SCOPED_TRACE(h);
    expect_pass_is_brute_force(s, SharedWall{}, h, KernelShape::wendland_c2, t.continuity, t.pressure,
                               t.diffusion, t.riemann_continuity, t.viscosity, t.riemann);
  }
}

// The Riemann wall: each fluid-wall pair sees the wall mirrored from its water side.
TEST(RatesPass, MirrorWallIsTheBruteForce) {
  const Set s = random_set(3);
  const AllTerms t;
  const MirrorWall wall{s.nx.data(), s.ny.data(), kG, 1. / (kC0 * kC0), -1e5};
  for (const Real h : {1.3, 2.5}) {
    SCOPED_TRACE(h);
    expect_pass_is_brute_force(s, wall, h, KernelShape::wendland_c2, t.continuity, t.pressure,
                               t.diffusion, t.riemann_continuity, t.viscosity, t.riemann);
  }
}

// The Riemann terms on reconstructed jumps read each pair's gradients, on
// either wall: the batches gather the neighbours' gradients as the sides.
TEST(RatesPass, ReconstructedRiemannTermsAreTheBruteForce) {
  const Set s = random_set(5);
  const AllTerms t;
  const MirrorWall wall{s.nx.data(), s.ny.data(), kG, 1. / (kC0 * kC0), -1e5};
  for (const Real h : {1.3, 2.5}) {
    SCOPED_TRACE(h);
    expect_pass_is_brute_force(s, wall, h, KernelShape::wendland_c2, t.continuity, t.pressure,
                               t.riemann_continuity_linear, t.viscosity, t.riemann_linear);
    expect_pass_is_brute_force(s, SharedWall{}, h, KernelShape::wendland_c2, t.continuity, t.pressure,
                               t.riemann_continuity_linear, t.viscosity, t.riemann_linear);
  }
}

// The shifting's sums on the same pass are `ParticleShifting::add` over every pair.
TEST(RatesPass, ShiftingSumsOnThePassAreTheBruteForce) {
  const Set s = random_set(4);
  const AllTerms t;
  const std::size_t n = s.x.size();
  for (const Real h : {1.3, 2.5}) {
    SCOPED_TRACE(h);
    const Kernel W(h * kD0, KernelShape::wendland_c2);
    ParticleShifting shifting{};
    shifting.coeff = 4. * W.h();
    shifting.inv_w_d0 = 1. / W.W(kD0);
    shifting.max_step = 0.05 * W.h();
    CellList cells;
    cells.build(s.x, s.y, W.support());
    Rates rates(n);
    std::vector<Real> r2min(n);
    std::vector<ShiftSum> got(n);
    const ParticleShifting::Sums sums{&shifting, &W, got.data()};
    const RatesVisitor v(SharedWall{}, s.sides.data(), s.kind.data(), W, rates, r2min.data(), sums,
                         t.continuity, t.pressure);
    cells.for_each_pair(s.x.data(), s.y.data(), W.support(), 2, v);

    std::vector<ShiftSum> want(n);
    const Real r2max = W.support() * W.support();
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = a + 1; b < n; ++b) {
        const Real rx = s.x[a] - s.x[b], ry = s.y[a] - s.y[b], r2 = rx * rx + ry * ry;
        if (r2 >= r2max || r2 == 0.) continue;
        const Real r = std::sqrt(r2);
        shifting.add(s.sides[a], s.sides[b], rx, ry, r2, W.W(r), W.F(r), want[a], want[b]);
      }
    }
    const auto fields = [](const ShiftSum& x) {
      return std::vector<Real>{x.gx, x.gy, x.nx, x.ny, x.rx, x.ry, x.divr, x.cx, x.cy};
    };
    std::vector<Real> scale(9, 0.);
    for (const ShiftSum& w : want) {
      const auto f = fields(w);
      for (std::size_t k = 0; k < 9; ++k) scale[k] = std::max(scale[k], std::abs(f[k]));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto g = fields(got[i]), w = fields(want[i]);
      for (std::size_t k = 0; k < 9; ++k) {
        EXPECT_NEAR(g[k], w[k], 1e-11 * scale[k]) << "particle " << i << ", sum " << k;
      }
    }
  }
}

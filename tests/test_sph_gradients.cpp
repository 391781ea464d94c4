/// \file test_sph_gradients.cpp
/// \brief The renormalised gradients (`GradientVisitor`) and the Riemann
///        terms on reconstructed jumps: a linear field's gradient is exact at
///        every fluid particle, at a free surface and beside a wall too; the
///        reconstructed terms then add nothing in a linear field, where the
///        plain ones dissipate at the surface; and they still damp a
///        particle-scale mode.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "impact/sph/cell_list.hpp"
#include "impact/sph/gradients.hpp"
#include "impact/sph/kernel.hpp"
#include "impact/sph/rates.hpp"

using namespace impact::sph;

namespace {

constexpr Real kD0 = 0.02, kRho0 = 1000., kC0 = 30., kG = 9.81;

/// A jittered block of water 0.6 x 0.3 m over two rows of bed particles,
/// its top a free surface; p, u, v linear in x and y in the water (the bed
/// holds other values, which the gradients must not see).
struct Block {
  std::vector<Real> x, y, nx, ny;
  std::vector<Kind> kind;
  std::vector<PairSide> sides;
};

constexpr Real kPx = 350., kPy = -kRho0 * kG;  // grad p [Pa/m]
constexpr Real kUx = 0.7, kUy = -0.3, kVx = 0.2, kVy = -0.7;  // grad u, grad v [1/s]

Block block(unsigned seed, Real mode = 0.) {
  Block s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> jitter(-0.15 * kD0, 0.15 * kD0);
  const int nx = 30, ny = 17;  // two bed rows, then 15 rows of water
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const bool bed = iy < 2;
      const Real x = (ix + 0.5) * kD0 + (bed ? 0. : jitter(rng));
      const Real y = (iy - 1.5) * kD0 + (bed ? 0. : jitter(rng));
      s.x.push_back(x);
      s.y.push_back(y);
      s.kind.push_back(bed ? Kind::bed : Kind::fluid);
      s.nx.push_back(0.);
      s.ny.push_back(bed ? 1. : 0.);
      const Real odd = ((ix + iy) % 2 == 0 ? 1. : -1.) * mode;  // a particle-scale (odd-even) pressure mode
      const Real p = bed ? 5e3 : 4e3 + kPx * x + kPy * y + odd;
      PairSide q;
      q.u = bed ? 0. : 0.1 + kUx * x + kUy * y;
      q.v = bed ? 0. : -0.2 + kVx * x + kVy * y;
      q.rho = kRho0 + p / (kC0 * kC0);
      q.log_rho = std::log(q.rho);
      q.inv_rho = 1. / q.rho;
      q.mass = kRho0 * kD0 * kD0;
      q.vol = q.mass / q.rho;
      q.prr = p / (q.rho * q.rho);
      s.sides.push_back(q);
    }
  }
  return s;
}

std::vector<PairGrad> gradients_of(const Block& s, const Kernel& W) {
  const std::size_t n = s.x.size();
  CellList cells;
  cells.build(s.x, s.y, W.support());
  std::vector<GradSum> sums(n);
  cells.for_each_pair(s.x.data(), s.y.data(), W.support(), 2,
                      GradientVisitor(s.sides.data(), s.kind.data(), W, sums.data()));
  std::vector<PairGrad> g(n);
  for (std::size_t i = 0; i < n; ++i) g[i] = GradientVisitor::solve(sums[i], 0.05);
  return g;
}

}  // namespace

// Every fluid particle, the surface rows and the rows on the bed included,
// gets the linear field's gradient to round-off.
TEST(Gradients, LinearFieldIsExactAtTheSurfaceAndTheWall) {
  for (const KernelShape shape : {KernelShape::wendland_c2, KernelShape::cubic_spline}) {
    const Kernel W((shape == KernelShape::wendland_c2 ? 2.0 : 1.3) * kD0, shape);
    const Block s = block(11);
    const std::vector<PairGrad> g = gradients_of(s, W);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (s.kind[i] != Kind::fluid) continue;
      EXPECT_NEAR(g[i].px, kPx, 1e-9 * std::abs(kPy)) << "particle " << i;
      EXPECT_NEAR(g[i].py, kPy, 1e-9 * std::abs(kPy)) << "particle " << i;
      EXPECT_NEAR(g[i].ux, kUx, 1e-9) << "particle " << i;
      EXPECT_NEAR(g[i].uy, kUy, 1e-9) << "particle " << i;
      EXPECT_NEAR(g[i].vx, kVx, 1e-9) << "particle " << i;
      EXPECT_NEAR(g[i].vy, kVy, 1e-9) << "particle " << i;
    }
  }
}

// A particle with too few neighbours to invert M (a lone pair in spray) gets no gradient.
TEST(Gradients, TooFewNeighboursGiveNone) {
  const Kernel W(2.0 * kD0, KernelShape::wendland_c2);
  Block s;
  for (int k = 0; k < 2; ++k) {
    s.x.push_back(0.5 + k * kD0);
    s.y.push_back(0.5);
    s.kind.push_back(Kind::fluid);
    PairSide q;
    q.u = k, q.v = 0., q.rho = kRho0, q.log_rho = std::log(kRho0), q.inv_rho = 1. / kRho0;
    q.mass = kRho0 * kD0 * kD0, q.vol = kD0 * kD0, q.prr = k * 100. / (kRho0 * kRho0);
    s.sides.push_back(q);
  }
  const std::vector<PairGrad> g = gradients_of(s, W);
  for (const PairGrad& x : g) {
    EXPECT_EQ(x.px, 0.);
    EXPECT_EQ(x.ux, 0.);
  }
}

namespace {

/// The rates of the water's particles from one Riemann term (the Riemann
/// wall on the bed), with the gradients where the term reads them.
template <class Term>
Rates rates_of(const Block& s, const Kernel& W, const Term& term, const std::vector<PairGrad>& g) {
  const std::size_t n = s.x.size();
  CellList cells;
  cells.build(s.x, s.y, W.support());
  Rates out(n);
  std::vector<Real> r2min(n);
  const MirrorWall wall{s.nx.data(), s.ny.data(), kG, 1. / (kC0 * kC0), -1e5};
  RatesVisitor v(wall, s.sides.data(), s.kind.data(), W, out, r2min.data(), NoShiftSums{}, term);
  v.set_gradients(g.data());
  cells.for_each_pair(s.x.data(), s.y.data(), W.support(), 2, v);
  return out;
}

/// The largest |d(log rho)/dt| and |acceleration| over the fluid particles
/// away from the bed (whose pairs with the wall keep the plain jumps).
struct Largest {
  Real dlr = 0., acc = 0.;
};
Largest largest(const Block& s, const Rates& r) {
  Largest m;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (s.kind[i] != Kind::fluid || s.y[i] < 5. * kD0) continue;
    m.dlr = std::max(m.dlr, std::abs(r[i].dlr));
    m.acc = std::max(m.acc, std::hypot(r[i].ax, r[i].ay));
  }
  return m;
}

const RiemannContinuity kContinuity{static_cast<PairReal>(1. / kC0), static_cast<PairReal>(0.)};
const RiemannDissipation kDissipation{static_cast<PairReal>(kC0), static_cast<PairReal>(1000. / kC0)};

}  // namespace

// In a linear field the reconstructed jumps vanish: the terms add nothing,
// at the free surface too, where the plain terms act on the truncated
// kernel (the pressure term by the field's gradient; the dissipation on
// every compressing pair).
TEST(ReconstructedRiemann, NothingInALinearField) {
  const Kernel W(2.0 * kD0, KernelShape::wendland_c2);
  const Block s = block(12);
  const std::vector<PairGrad> g = gradients_of(s, W);
  const Largest plain_c = largest(s, rates_of(s, W, kContinuity, g));
  const Largest plain_d = largest(s, rates_of(s, W, kDissipation, g));
  const Largest rec_c = largest(s, rates_of(s, W, RiemannContinuityLinear{kContinuity}, g));
  const Largest rec_d = largest(s, rates_of(s, W, RiemannDissipationLinear{kDissipation}, g));
  std::printf("continuity d(log rho)/dt: plain %.3e, reconstructed %.3e 1/s\n", plain_c.dlr, rec_c.dlr);
  std::printf("dissipation acceleration: plain %.3e, reconstructed %.3e m/s2\n", plain_d.acc, rec_d.acc);
  ASSERT_GT(plain_c.dlr, 0.);
  ASSERT_GT(plain_d.acc, 0.);
  EXPECT_LT(rec_c.dlr, 1e-9 * plain_c.dlr);
  EXPECT_LT(rec_d.acc, 1e-9 * plain_d.acc);
}

// An odd-even pressure mode on the linear field is still damped: the
// reconstructed continuity term's rate is the plain term's on the mode alone
// to within the gradients' share of the mode (a few % on a jittered lattice).
TEST(ReconstructedRiemann, ParticleScaleModeIsStillDamped) {
  const Kernel W(2.0 * kD0, KernelShape::wendland_c2);
  const Real mode = 200.;
  const Block s = block(13, mode), lin = block(13);
  const std::vector<PairGrad> g = gradients_of(s, W), g0 = gradients_of(lin, W);
  const Rates rec = rates_of(s, W, RiemannContinuityLinear{kContinuity}, g);
  // the plain term on the mode alone: the field less the linear one
  const Rates plain = rates_of(s, W, kContinuity, g);
  const Rates plain_lin = rates_of(lin, W, kContinuity, g0);
  Real dot = 0., norm = 0., diff = 0.;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (s.kind[i] != Kind::fluid || s.y[i] < 5. * kD0 || s.y[i] > 0.3 - 5. * kD0) continue;
    const Real want = plain[i].dlr - plain_lin[i].dlr;
    dot += rec[i].dlr * want;
    norm += want * want;
    diff += (rec[i].dlr - want) * (rec[i].dlr - want);
  }
  ASSERT_GT(norm, 0.);
  EXPECT_GT(dot / norm, 0.9);             // the same damping, in sign and size
  EXPECT_LT(std::sqrt(diff / norm), 0.2);  // to within the gradients' share
}

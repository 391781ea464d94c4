/// \file test_sph_shifting.cpp
/// \brief The particle-shifting term against hand-built configurations,
///        every pair summed by brute force: a regular lattice is left where
///        it is, a particle pushed towards a neighbour is moved back away from
///        it, a free-surface particle is not moved, a near-surface one only
///        along the surface, and a uniform density gradient is carried with
///        the move to first order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "impact/sph/kernel.hpp"
#include "impact/sph/shifting.hpp"
#include "impact/sph/terms.hpp"

using namespace impact::sph;

namespace {

constexpr Real d0 = 0.01, h = 1.3 * d0, rho0 = 1000.;

struct Cloud {
  std::vector<Real> x, y;
  std::vector<PairSide> sides;
  void add(Real px, Real py, Real rho = rho0) {
    x.push_back(px);
    y.push_back(py);
    PairSide s{};
    s.rho = rho;
    s.inv_rho = 1. / rho;
    s.mass = rho0 * d0 * d0;
    s.vol = s.mass / rho;
    sides.push_back(s);
  }
};

/// A square lattice of n x n particles at d0, lower-left corner at the origin.
Cloud lattice(int n, Real (*rho)(Real, Real) = nullptr) {
  Cloud c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Real px = i * d0, py = j * d0;
      c.add(px, py, rho ? rho(px, py) : rho0);
    }
  return c;
}

ParticleShifting term() {
  const Kernel W(h);
  ParticleShifting s;
  s.coeff = 4. * h * 10.;  // U = 10 m/s
  s.inv_w_d0 = 1. / W.W(d0);
  s.max_step = 0.05 * h;
  return s;
}

/// Every pair once, by brute force, through the term's visitor.
std::vector<ShiftSum> sums(const Cloud& c, const ParticleShifting& s) {
  const Kernel W(h);
  std::vector<ShiftSum> out(c.x.size());
  const ParticleShifting::Visitor v(s, c.sides.data(), W, out.data());
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    auto a = v.begin(static_cast<std::int32_t>(i));
    for (std::size_t j = i + 1; j < c.x.size(); ++j) {
      const Real rx = c.x[i] - c.x[j], ry = c.y[i] - c.y[j], r2 = rx * rx + ry * ry;
      if (r2 < W.support() * W.support()) v.pair(a, static_cast<std::int32_t>(j), rx, ry, r2);
    }
    v.end(static_cast<std::int32_t>(i), a);
  }
  return out;
}

std::size_t index(int n, int i, int j) { return static_cast<std::size_t>(i * n + j); }

}  // namespace

TEST(Shifting, RegularLatticeStaysPutAndReadsFullInside) {
  const int n = 11;
  const Cloud c = lattice(n);
  const auto s = term();
  const auto S = sums(c, s);
  const ShiftSum& mid = S[index(n, 5, 5)];
  EXPECT_NEAR(mid.divr, 2., 0.05);  // div r = 2 inside a 2D fluid
  Real dx, dy;
  s.shift(mid, s.near_by_divr(mid), 1e-6, dx, dy);
  EXPECT_LT(std::hypot(dx, dy), 1e-12 * d0);
  // a corner of the block is a free surface: no shift at all
  EXPECT_LT(S[index(n, 0, 0)].divr, s.surface_divr);
  s.shift(S[index(n, 0, 0)], s.near_by_divr(S[index(n, 0, 0)]), 1e-6, dx, dy);
  EXPECT_EQ(dx, 0.);
  EXPECT_EQ(dy, 0.);
}

TEST(Shifting, ParticlePushedTowardsANeighbourIsMovedBack) {
  const int n = 11;
  Cloud c = lattice(n);
  const std::size_t k = index(n, 5, 5);
  c.x[k] += 0.3 * d0;  // towards its neighbour at (6, 5)
  const auto s = term();
  const auto S = sums(c, s);
  Real dx, dy;
  s.shift(S[k], s.near_by_divr(S[k]), 1e-6, dx, dy);
  EXPECT_LT(dx, 0.) << "moved back towards its lattice site";
  EXPECT_LT(std::abs(dy), 1e-9 * std::abs(dx));
  // the neighbour it crowds is pushed the other way
  s.shift(S[index(n, 6, 5)], s.near_by_divr(S[index(n, 6, 5)]), 1e-6, dx, dy);
  EXPECT_GT(dx, 0.);
}

TEST(Shifting, NearTheSurfaceOnlyAlongIt) {
  const int n = 11;
  const auto s = term();
  // div r across the top rows of a lattice: the surface row is a free
  // surface; one row below, the kernel (2h = 2.6 d0) still misses a little
  // of the fluid above, two rows below it is inside
  const auto S0 = sums(lattice(n), s);
  std::printf("div r: surface %.3f, 1 d0 below %.3f, 2 d0 below %.3f; next to a corner %.3f\n",
              S0[index(n, 5, n - 1)].divr, S0[index(n, 5, n - 2)].divr, S0[index(n, 5, n - 3)].divr,
              S0[index(n, 1, n - 2)].divr);
  EXPECT_LT(S0[index(n, 5, n - 1)].divr, s.surface_divr);
  EXPECT_GE(S0[index(n, 5, n - 3)].divr, s.near_surface_divr);
  // one particle in from a corner of the block (open above and to the left):
  // near the surface, so shifted along it only
  Cloud c = lattice(n);
  const std::size_t k = index(n, 1, n - 2);
  c.x[k] += 0.2 * d0;
  c.y[k] -= 0.1 * d0;
  const auto S = sums(c, s);
  ASSERT_GE(S[k].divr, s.surface_divr);
  ASSERT_LT(S[k].divr, s.near_surface_divr);
  Real dx, dy;
  s.shift(S[k], s.near_by_divr(S[k]), 1e-6, dx, dy);
  const Real nx = S[k].nx, ny = S[k].ny, nn = std::hypot(nx, ny);
  EXPECT_NEAR((dx * nx + dy * ny) / nn, 0., 1e-12 * d0) << "nothing along the surface normal";
  EXPECT_GT(std::hypot(dx, dy), 0.) << "but moved along the surface";
}

TEST(Shifting, DensityGradientIsReadToFirstOrder) {
  const int n = 11;
  // rho = rho0 (1 + 0.01 x / d0): grad rho = (10 rho0 / m) along x... per metre: 0.01 rho0 / d0
  const Cloud c = lattice(n, [](Real px, Real) { return rho0 * (1. + 0.01 * px / d0); });
  const auto S = sums(c, term());
  const ShiftSum& mid = S[index(n, 5, 5)];
  const Real want = 0.01 * rho0 / d0;
  EXPECT_NEAR(mid.rx, want, 0.05 * want);
  EXPECT_NEAR(mid.ry, 0., 1e-6 * want);
}

// With every particle shifted, "near a free surface" is the kernel's
// reach of a free-surface particle (Sun et al.): below a flat surface every
// row whose kernel sees past it is marked, deeper rows are not, whichever
// the kernel; and a crowded particle inside stays unmarked, so that the
// shift that parts it from its neighbour is kept whole.
TEST(Shifting, NearSurfaceIsTheKernelsReachOfTheSurface) {
  for (const auto& [shape, ratio] :
       {std::pair{KernelShape::cubic_spline, 1.3}, std::pair{KernelShape::wendland_c2, 2.0}}) {
    const Kernel W(ratio * d0, shape);
    const int n = 17;
    ParticleShifting s = term();
    s.inv_w_d0 = 1. / W.W(d0);
    Cloud c = lattice(n);
    const std::size_t crowded = index(n, n / 2, n / 2);
    c.x[crowded] += 0.3 * d0;  // deep inside, pushed towards a neighbour
    std::vector<ShiftSum> S(c.x.size());
    const ParticleShifting::Visitor v(s, c.sides.data(), W, S.data());
    std::vector<Kind> kind(c.x.size(), Kind::fluid);
    std::vector<std::uint8_t> near(c.x.size(), 0);
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t i = 0; i < c.x.size(); ++i) {
        const NearSurface ns(S.data(), kind.data(), s.surface_divr, near.data());
        auto a = v.begin(static_cast<std::int32_t>(i));
        auto b = ns.begin(static_cast<std::int32_t>(i));
        for (std::size_t j = i + 1; j < c.x.size(); ++j) {
          const Real rx = c.x[i] - c.x[j], ry = c.y[i] - c.y[j], r2 = rx * rx + ry * ry;
          if (r2 >= W.support() * W.support()) continue;
          if (pass == 0) v.pair(a, static_cast<std::int32_t>(j), rx, ry, r2);
          else ns.pair(b, static_cast<std::int32_t>(j), rx, ry, r2);
        }
        if (pass == 0) v.end(static_cast<std::int32_t>(i), a);
        else ns.end(static_cast<std::int32_t>(i), b);
      }
    for (int k = 1; k <= n / 2; ++k) {  // the middle column, down from the top row
      const bool reach = k * d0 < W.support();
      EXPECT_EQ(near[index(n, n / 2, n - 1 - k)] != 0, reach) << "h/d0 " << ratio << ": row " << k << " below the surface";
    }
    EXPECT_EQ(near[crowded], 0) << "h/d0 " << ratio;
    Real dx, dy;
    s.shift(S[crowded], near[crowded] != 0, 1e-6, dx, dy);
    EXPECT_LT(dx, 0.) << "h/d0 " << ratio << ": moved back from its neighbour";
  }
}

TEST(Shifting, GatheredSumsAreThePairPassSums) {
  // The tension-only scope gathers a particle's sums from its neighbours;
  // they must be the sums the pair pass forms for both particles of each
  // pair at once, on a disordered cloud with a density gradient.
  Cloud c;
  unsigned state = 12345u;
  auto jitter = [&] {
    state = state * 1664525u + 1013904223u;
    return (static_cast<Real>(state >> 8) / static_cast<Real>(1u << 24) - 0.5) * 0.3 * d0;
  };
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) c.add(i * d0 + jitter(), j * d0 + jitter(), rho0 * (1. + 0.01 * j));
  const auto s = term();
  const Kernel W(h);
  const auto S = sums(c, s);
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    ShiftSum g;
    for (std::size_t j = 0; j < c.x.size(); ++j) {
      const Real rx = c.x[i] - c.x[j], ry = c.y[i] - c.y[j], r2 = rx * rx + ry * ry;
      if (j == i || r2 >= W.support() * W.support()) continue;
      const Real r = std::sqrt(r2);
      s.gather(c.sides[i], c.sides[j], rx, ry, r2, W.W(r), W.F(r, 1. / r), g);
    }
    const Real scale = 1. / d0;  // the gradient sums' size [1/m]
    EXPECT_NEAR(g.gx, S[i].gx, 1e-12 * scale) << i;
    EXPECT_NEAR(g.gy, S[i].gy, 1e-12 * scale) << i;
    EXPECT_NEAR(g.nx, S[i].nx, 1e-12 * scale) << i;
    EXPECT_NEAR(g.ny, S[i].ny, 1e-12 * scale) << i;
    EXPECT_NEAR(g.cx, S[i].cx, 1e-12 * scale) << i;
    EXPECT_NEAR(g.cy, S[i].cy, 1e-12 * scale) << i;
    EXPECT_NEAR(g.rx, S[i].rx, 1e-12 * rho0 * scale) << i;
    EXPECT_NEAR(g.ry, S[i].ry, 1e-12 * rho0 * scale) << i;
    EXPECT_NEAR(g.divr, S[i].divr, 1e-12) << i;
  }
}

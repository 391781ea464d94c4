/// \file test_cell_list.cpp
/// \brief Cell-list neighbours equal brute force: lattice, random, periodic.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "impact/sph/cell_list.hpp"

using namespace impact::sph;

namespace {

void expect_same_as_brute_force(const std::vector<Real>& x, const std::vector<Real>& y, Real radius,
                                const Periodicity& per = {}) {
  CellList cl;
  cl.build(x, y, radius, per);
  const auto ref = brute_force_neighbours(x, y, radius, per);
  std::size_t total = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::int32_t> got;
    cl.for_each_near(x[i], y[i], radius, static_cast<std::int32_t>(i), x, y,
                     [&](std::int32_t j, Real, Real, Real) { got.push_back(j); });
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, ref[i]) << "particle " << i;
    total += got.size();
  }
  EXPECT_GT(total, x.size());  // the test is not vacuous
}

}  // namespace

TEST(CellList, LatticeEqualsBruteForce) {
  std::vector<Real> x, y;
  const Real d0 = 0.01;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 17; ++j) {
      x.push_back((i + 0.5) * d0);
      y.push_back((j + 0.5) * d0);
    }
  expect_same_as_brute_force(x, y, 2.6 * d0);
}

TEST(CellList, RandomPointsEqualBruteForce) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<Real> ux(-0.3, 0.7), uy(0., 0.2);
  std::vector<Real> x(1500), y(1500);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
  }
  expect_same_as_brute_force(x, y, 0.026);
}

TEST(CellList, PeriodicInYEqualsBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> ux(0., 0.3), uy(0., 0.1);
  std::vector<Real> x(800), y(800);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
  }
  Periodicity per{true, 0., 0.1};
  expect_same_as_brute_force(x, y, 0.026, per);
}

TEST(CellList, ProbeOutsideGridFindsNothingOrEdgeParticles) {
  std::vector<Real> x{0., 0.01}, y{0., 0.};
  CellList cl;
  cl.build(x, y, 0.026);
  int n = 0;
  cl.for_each_near(5., 5., 0.026, -1, x, y, [&](std::int32_t, Real, Real, Real) { ++n; });
  EXPECT_EQ(n, 0);
  cl.for_each_near(0.03, 0., 0.026, -1, x, y, [&](std::int32_t, Real, Real, Real) { ++n; });
  EXPECT_EQ(n, 1);
}

/// \file test_cell_list.cpp
/// \brief Cell-list neighbours equal brute force: lattice, random, periodic.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "impact/sph/cell_list.hpp"
#include "impact/sph/pair_list.hpp"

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

/// Records the pairs a pair loop visits, with the offset it reports.
struct PairRecorder {
  std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>>* per_thread;
  const std::vector<Real>* x;
  const std::vector<Real>* y;
  Periodicity per;
  std::int32_t begin(std::int32_t i) const { return i; }
  void pair(std::int32_t i, std::int32_t j, Real rx, Real ry, Real r2) const {
    (*per_thread)[static_cast<std::size_t>(omp_get_thread_num())].emplace_back(std::min(i, j), std::max(i, j));
    // The offset is x_i - x_j of the nearest image.
    EXPECT_DOUBLE_EQ(rx, (*x)[i] - (*x)[j]);
    Real dy = (*y)[i] - (*y)[j];
    if (per.y) dy -= per.period() * std::round(dy / per.period());
    EXPECT_NEAR(ry, dy, 1e-12);
    EXPECT_NEAR(r2, rx * rx + ry * ry, 1e-15);
  }
  void end(std::int32_t, std::int32_t) const {}
};

/// Every pair within the radius exactly once, from brute force.
std::vector<std::pair<std::int32_t, std::int32_t>> brute_pairs(const std::vector<Real>& x,
                                                              const std::vector<Real>& y, Real radius,
                                                              const Periodicity& per) {
  const auto ref = brute_force_neighbours(x, y, radius, per);
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  for (std::size_t i = 0; i < ref.size(); ++i)
    for (std::int32_t j : ref[i])
      if (static_cast<std::int32_t>(i) < j) out.emplace_back(static_cast<std::int32_t>(i), j);
  return out;
}

/// The cell list's pair loop and the pair list built from it (the arrays put
/// in cell order first) both visit each pair once, on 1 and 2 threads.
void expect_pairs_as_brute_force(std::vector<Real> x, std::vector<Real> y, Real radius,
                                 const Periodicity& per = {}) {
  CellList order;
  order.build(x, y, radius * 1.2, per);
  std::vector<Real> xs(x.size()), ys(y.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    xs[k] = x[order.sorted()[k]];
    ys[k] = y[order.sorted()[k]];
  }
  x.swap(xs);
  y.swap(ys);
  const auto ref = brute_pairs(x, y, radius, per);
  ASSERT_GT(ref.size(), x.size());  // not vacuous
  for (int threads : {1, 2}) {
    for (bool use_list : {false, true}) {
      CellList cl;
      cl.build(x, y, radius * 1.2, per);
      std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> seen(2);
      const PairRecorder rec{&seen, &x, &y, per};
      std::uint64_t n = 0;
      if (use_list) {
        PairList pl;
        pl.build(cl, x, y, radius, 0.2 * radius, threads);
        n = pl.for_each_pair(x.data(), y.data(), threads, rec);
      } else {
        n = cl.for_each_pair(x.data(), y.data(), radius, threads, rec);
      }
      auto got = seen[0];
      got.insert(got.end(), seen[1].begin(), seen[1].end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(n, got.size());
      EXPECT_EQ(got, ref) << threads << " threads, " << (use_list ? "pair list" : "cell list");
    }
  }
}

}  // namespace

TEST(PairLoop, LatticeEachPairOnce) {
  std::vector<Real> x, y;
  const Real d0 = 0.01;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 17; ++j) {
      x.push_back((i + 0.5) * d0);
      y.push_back((j + 0.5) * d0);
    }
  expect_pairs_as_brute_force(x, y, 2.6 * d0);
}

TEST(PairLoop, RandomPointsEachPairOnce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> ux(-0.3, 0.7), uy(0., 0.2);
  std::vector<Real> x(1500), y(1500);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
  }
  expect_pairs_as_brute_force(x, y, 0.026);
}

TEST(PairLoop, PeriodicInYEachPairOnce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> ux(0., 0.3), uy(0., 0.1);
  std::vector<Real> x(800), y(800);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = ux(rng);
    y[i] = uy(rng);
  }
  expect_pairs_as_brute_force(x, y, 0.026, Periodicity{true, 0., 0.1});
}

TEST(PairLoop, PairListKeepsEveryPairWhileWithinHalfTheSkin) {
  // Build, move every point by less than skin / 2 in a random direction: the
  // list still finds every pair of the moved points.
  std::mt19937 rng(9);
  std::uniform_real_distribution<Real> ux(0., 0.5), uy(0., 0.2), ua(0., 6.283185307179586);
  std::vector<Real> x0(1200), y0(1200);
  for (std::size_t i = 0; i < x0.size(); ++i) {
    x0[i] = ux(rng);
    y0[i] = uy(rng);
  }
  const Real radius = 0.026, skin = 0.2 * radius;
  CellList order;
  order.build(x0, y0, radius + skin);
  std::vector<Real> x(x0.size()), y(y0.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = x0[order.sorted()[k]];
    y[k] = y0[order.sorted()[k]];
  }
  CellList cl;
  cl.build(x, y, radius + skin);
  PairList pl;
  pl.build(cl, x, y, radius, skin, 2);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Real a = ua(rng);
    x[k] += 0.49 * skin * std::cos(a);
    y[k] += 0.49 * skin * std::sin(a);
  }
  std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> seen(2);
  (void)pl.for_each_pair(x.data(), y.data(), 2, PairRecorder{&seen, &x, &y, {}});
  auto got = seen[0];
  got.insert(got.end(), seen[1].begin(), seen[1].end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, brute_pairs(x, y, radius, {}));
}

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

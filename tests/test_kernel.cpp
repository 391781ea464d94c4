/// \file test_kernel.cpp
/// \brief The kernels (cubic spline, Wendland C2) by their properties:
///        partition of unity and zero gradient sum on a lattice, unit
///        integral, compact support, smoothness, and F = W'/r.
#include <gtest/gtest.h>

#include <cmath>

#include "impact/sph/kernel.hpp"

using impact::sph::Kernel;
using impact::sph::KernelShape;

class Kernels : public ::testing::TestWithParam<KernelShape> {};
INSTANTIATE_TEST_SUITE_P(Shapes, Kernels,
                         ::testing::Values(KernelShape::cubic_spline, KernelShape::wendland_c2),
                         [](const ::testing::TestParamInfo<KernelShape>& p) {
                           return p.param == KernelShape::cubic_spline ? "CubicSpline" : "WendlandC2";
                         });

TEST_P(Kernels, PartitionOfUnityOnLattice) {
  // At the smoothing length each is used with: the cubic spline at the
  // paper's 1.3 d0; the Wendland kernel reproduces a constant this well only
  // with more neighbours (at 1.3 d0 its sum is 0.6 % off and its gradient
  // sum 3.6 % of 1/d0), at 2 d0.
  const double d0 = 0.01;
  const Kernel W((GetParam() == KernelShape::cubic_spline ? 1.3 : 2.0) * d0, GetParam());
  for (double ox : {0., 0.3, 0.5}) {
    double sum = 0., gx = 0., gy = 0.;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        const double rx = (ox + i) * d0, ry = (0.2 + j) * d0;  // point off the lattice
        const double r = std::hypot(rx, ry);
        sum += W.W(r) * d0 * d0;
        gx += rx * W.F(r) * d0 * d0;
        gy += ry * W.F(r) * d0 * d0;
      }
    EXPECT_NEAR(sum, 1., 5e-3) << ox;
    EXPECT_NEAR(gx * d0, 0., 5e-3) << ox;  // gradient sum is zero (scaled by d0 to be dimensionless)
    EXPECT_NEAR(gy * d0, 0., 5e-3) << ox;
  }
}

TEST_P(Kernels, NormalisationIntegral) {
  // int W dA = 1 by quadrature in r.
  const Kernel W(0.5, GetParam());
  double s = 0.;
  const int n = 200000;
  const double dr = 1. / n;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * dr;
    s += 2. * M_PI * r * W.W(r) * dr;
  }
  EXPECT_NEAR(s, 1., 1e-9);
}

TEST_P(Kernels, CompactSupportAndSmooth) {
  const Kernel W(0.1, GetParam());
  EXPECT_EQ(W.W(0.2), 0.);
  EXPECT_EQ(W.W(0.25), 0.);
  EXPECT_EQ(W.dW(0.2), 0.);
  EXPECT_GT(W.W(0.1999), 0.);
  // Continuous value and slope at q = 1.
  EXPECT_NEAR(W.W(0.1 - 1e-9), W.W(0.1 + 1e-9), 1e-6);
  EXPECT_NEAR(W.dW(0.1 - 1e-9), W.dW(0.1 + 1e-9), 1e-4);
  // Monotone decreasing on (0, 2h).
  for (double r = 0.001; r < 0.2; r += 0.001) EXPECT_LE(W.dW(r), 0.);
}

TEST_P(Kernels, DerivativeMatchesFiniteDifferenceAndFIsDWOverR) {
  const Kernel W(0.1, GetParam());
  for (double r = 0.005; r < 0.2; r += 0.0137) {
    const double e = 1e-7;
    EXPECT_NEAR(W.dW(r), (W.W(r + e) - W.W(r - e)) / (2 * e), 1e-4 * std::abs(W.dW(0.1)));
    EXPECT_NEAR(W.F(r), W.dW(r) / r, 1e-9 * std::abs(W.F(r)) + 1e-12);
  }
}

TEST_P(Kernels, GradientIsTheDerivativeAlongEveryDirection) {
  // grad_i W_ij = (x_i - x_j) F(r) is the gradient of W(|x_i - x_j|) in x_i:
  // central differences of W in x and y, at points across both kernel pieces.
  const Kernel W(0.013, GetParam());
  const double xj = 0.3, yj = 0.1, e = 1e-8;
  for (double a = 0.1; a < 6.3; a += 0.7) {
    for (double r : {0.002, 0.009, 0.0131, 0.02, 0.0259}) {
      const double xi = xj + r * std::cos(a), yi = yj + r * std::sin(a);
      auto w = [&](double x, double y) { return W.W(std::hypot(x - xj, y - yj)); };
      const double gx = (w(xi + e, yi) - w(xi - e, yi)) / (2 * e);
      const double gy = (w(xi, yi + e) - w(xi, yi - e)) / (2 * e);
      const double F = W.F(r);
      const double scale = std::abs(W.dW(0.013));
      EXPECT_NEAR((xi - xj) * F, gx, 1e-5 * scale) << "r " << r << " angle " << a;
      EXPECT_NEAR((yi - yj) * F, gy, 1e-5 * scale) << "r " << r << " angle " << a;
      // The pair loop's form, given 1 / r, is the same function.
      EXPECT_NEAR(W.F(r, 1. / r), F, 1e-12 * std::abs(F));
    }
  }
  EXPECT_EQ(W.F(0.03, 1. / 0.03), 0.);  // beyond the support
}

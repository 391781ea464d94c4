/// \file test_kernel.cpp
/// \brief The cubic spline by its properties: partition of unity and zero
///        gradient sum on a lattice, compact support, symmetry, and F = W'/r.
#include <gtest/gtest.h>

#include <cmath>

#include "impact/sph/kernel.hpp"

using impact::sph::CubicSpline;

TEST(Kernel, PartitionOfUnityOnLattice) {
  const double d0 = 0.01;
  const CubicSpline W(1.3 * d0);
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

TEST(Kernel, NormalisationIntegral) {
  // int W dA = 1 by quadrature in r.
  const CubicSpline W(0.5);
  double s = 0.;
  const int n = 200000;
  const double dr = 1. / n;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * dr;
    s += 2. * M_PI * r * W.W(r) * dr;
  }
  EXPECT_NEAR(s, 1., 1e-9);
}

TEST(Kernel, CompactSupportAndSmooth) {
  const CubicSpline W(0.1);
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

TEST(Kernel, DerivativeMatchesFiniteDifferenceAndFIsDWOverR) {
  const CubicSpline W(0.1);
  for (double r = 0.005; r < 0.2; r += 0.0137) {
    const double e = 1e-7;
    EXPECT_NEAR(W.dW(r), (W.W(r + e) - W.W(r - e)) / (2 * e), 1e-4 * std::abs(W.dW(0.1)));
    EXPECT_NEAR(W.F(r), W.dW(r) / r, 1e-9 * std::abs(W.F(r)) + 1e-12);
  }
}

TEST(Kernel, GradientAntisymmetric) {
  // grad_i W_ij = -grad_j W_ji: (x_i - x_j) F(r) flips sign exactly.
  const CubicSpline W(0.013);
  const double xi = 0.3, yi = 0.1, xj = 0.311, yj = 0.093;
  const double r = std::hypot(xi - xj, yi - yj);
  EXPECT_EQ((xi - xj) * W.F(r), -((xj - xi) * W.F(r)));
  EXPECT_EQ(W.W(r), W.W(std::hypot(xj - xi, yj - yi)));
}


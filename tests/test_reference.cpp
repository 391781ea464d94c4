/// \file test_reference.cpp
/// \brief The analytic references against closed forms and their own definitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "impact/compare/reference.hpp"

using namespace impact::compare;

namespace {
constexpr double kCatalan = 0.915965594177219015054603514932384110774;
constexpr double kZeta3 = 1.202056903159594285399738161511449990765;
}  // namespace

TEST(Reference, Joukowsky) { EXPECT_DOUBLE_EQ(joukowsky(1000., 1400., 10.), 1.4e7); }

TEST(Reference, TaitShockSatisfiesRankineHugoniot) {
  for (double c0 : {700., 1400.}) {
    const double rho0 = 1000., v0 = 10., g = 7.;
    const TaitShock s = tait_stopping_shock(rho0, c0, v0, g);
    const double B = rho0 * c0 * c0 / g;
    // Mass and momentum across the shock, and the EOS behind it.
    EXPECT_NEAR(s.rho * s.speed, rho0 * (s.speed + v0), 1e-9 * s.rho * s.speed);
    EXPECT_NEAR(s.p, rho0 * (s.speed + v0) * v0, 1e-9 * s.p);
    EXPECT_NEAR(s.p, B * (std::pow(s.rho / rho0, g) - 1.), 1e-7 * s.p);
    // The weak-shock expansion p_J (1 + (gamma + 1) v0 / (4 c0)) to second order.
    const double pJ = rho0 * c0 * v0;
    EXPECT_NEAR(s.p / pJ, 1. + (g + 1.) * v0 / (4. * c0), 3. * std::pow(v0 / c0, 2) * 10.);
  }
}

TEST(Reference, LinearEosShockSatisfiesRankineHugoniot) {
  for (double c0 : {700., 1400.}) {
    const double rho0 = 1000., v0 = 10.;
    const TaitShock s = linear_stopping_shock(rho0, c0, v0);
    // Mass and momentum across the shock, and rho = rho0 + p / c0^2 behind it.
    EXPECT_NEAR(s.rho * s.speed, rho0 * (s.speed + v0), 1e-9 * s.rho * s.speed);
    EXPECT_NEAR(s.p, rho0 * (s.speed + v0) * v0, 1e-9 * s.p);
    EXPECT_NEAR(s.rho, rho0 + s.p / (c0 * c0), 1e-9 * s.rho);
    EXPECT_NEAR(s.p / (rho0 * c0 * v0), 1. + v0 / (2. * c0), std::pow(v0 / c0, 2));
  }
}

TEST(Reference, AcousticSeriesStartsAtJoukowskyBelowTheSurface) {
  const double h0 = 0.5, c0 = 1400., pJ = 1.4e7;
  const double t = 0.01 * h0 / c0;
  for (double y : {0., 0.1, 0.25, 0.4, 0.48}) {
    EXPECT_NEAR(acoustic_wall_pressure(y, t, h0, c0, pJ) / pJ, 1., 1e-4) << y;
  }
  EXPECT_EQ(acoustic_wall_pressure(0.6, t, h0, c0, pJ), 0.);  // above the water
}

TEST(Reference, AcousticSeriesHoldsJoukowskyAtTheBedUntilH0OverC0) {
  const double h0 = 0.5, c0 = 1400., pJ = 1.4e7;
  for (double tau : {0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.98}) {
    EXPECT_NEAR(acoustic_wall_pressure(0., tau * h0 / c0, h0, c0, pJ) / pJ, 1., 1e-4) << tau;
  }
  // Then the relief from the free surface arrives and the pressure falls.
  EXPECT_LT(acoustic_wall_pressure(0., 1.2 * h0 / c0, h0, c0, pJ), 0.9 * pJ);
  EXPECT_LT(acoustic_wall_pressure(0., 2.5 * h0 / c0, h0, c0, pJ), 0.);  // rings negative
}

TEST(Reference, AcousticSeriesMatchesImageSolutionOnTheSurfaceSide) {
  // Near the surface, before the bed reflection can arrive (c0 t < y + ... ),
  // the wall pressure at depth d = h0 - y is the half-plane result: p_J for
  // c0 t < d, and p_J (1 - (2/pi) arccos(d / (c0 t))) after (2D image source).
  const double h0 = 0.5, c0 = 1400., pJ = 1.4e7, y = 0.4, d = h0 - y;
  for (double ct : {0.12, 0.15, 0.2, 0.3}) {  // before the bed image (2 h0 - d = 0.9) matters
    const double exact = pJ * (1. - (2. / std::numbers::pi) * std::acos(d / ct));
    EXPECT_NEAR(acoustic_wall_pressure(y, ct / c0, h0, c0, pJ) / pJ, exact / pJ, 2e-4) << ct;
  }
}

TEST(Reference, PressureImpulseClosedForms) {
  const double h0 = 0.5, rho0 = 1000., v0 = 10.;
  EXPECT_NEAR(pressure_impulse(0., h0, rho0, v0) / (rho0 * v0 * h0),
              8. * kCatalan / (std::numbers::pi * std::numbers::pi), 1e-6);
  EXPECT_NEAR(pressure_impulse(0., h0, rho0, v0) / (rho0 * v0 * h0), 0.7425, 1e-4);
  EXPECT_NEAR(wall_impulse(h0, rho0, v0) / (rho0 * v0 * h0 * h0),
              14. * kZeta3 / std::pow(std::numbers::pi, 3), 1e-8);
  EXPECT_NEAR(wall_impulse(h0, rho0, v0) / (rho0 * v0 * h0 * h0), 0.5428, 1e-4);
  EXPECT_NEAR(pressure_impulse(h0 * 0.999999, h0, rho0, v0), 0., 1e-3 * rho0 * v0 * h0);
}

TEST(Reference, ImpulseSurfaceSpeedIsTheSlopeOfTheSeries) {
  // Brute force: the 2D pressure impulse P(x, y) summed term by term and
  // differentiated across the free surface by a centred difference.
  const double h0 = 0.5, rho0 = 1000., v0 = 6.334, pi = std::numbers::pi;
  const auto P = [&](double x, double y) {
    double S = 0.;
    for (int n = 0; n < 20000; ++n) {
      const double m = (n + 0.5) * pi;
      S += ((n % 2) ? -2. : 2.) * std::cos(m * y / h0) * std::exp(-m * x / h0) / (m * m);
    }
    return rho0 * v0 * h0 * S;
  };
  for (double x : {0.005, 0.0125, 0.05, 0.25, 1.0}) {
    const double dy = 1e-4 * x;
    const double brute = -(P(x, h0 + dy) - P(x, h0 - dy)) / (2. * dy) / rho0;
    EXPECT_NEAR(impulse_surface_speed(x, h0, v0) / brute, 1., 1e-5) << x;
  }
  // Near the wall it grows as (2 v0 / pi) ln(4 h0 / (pi x)); far from it it
  // decays as (4 v0 / pi) exp(-pi x / (2 h0)).
  EXPECT_NEAR(impulse_surface_speed(1e-6, h0, v0), 2. * v0 / pi * std::log(4. * h0 / (pi * 1e-6)), 1e-6 * v0);
  EXPECT_NEAR(impulse_surface_speed(4. * h0, h0, v0), 4. * v0 / pi * std::exp(-2. * pi), 1e-4 * v0);
}

TEST(Reference, BoreRoundTrip) {
  for (double v0 : {0.1, 1., 3.}) {
    const Bore b = reflected_bore(0.5, v0, 9.81, 1000.);
    EXPECT_GT(b.h1, 0.5);
    EXPECT_NEAR(bore_inflow_speed(0.5, b.h1, 9.81), v0, 1e-10);
    EXPECT_NEAR(b.speed * (b.h1 - 0.5), 0.5 * v0, 1e-10);  // mass across the bore
    EXPECT_NEAR(b.wall_force, 0.5 * 1000. * 9.81 * b.h1 * b.h1, 1e-9);
  }
}

/// The series as summed term by term with each cosine computed directly
/// (brute force): the library's recurrence for the cosines must not move it.
TEST(Acoustic, MatchesTheTermByTermSum) {
  const double h0 = 0.5, c0 = 1400., pJ = 1.4e7, pi = std::numbers::pi;
  const std::vector<double> ys{0.0, 0.01, 0.137, 0.25, 0.49};
  for (double tau : {0.02, 0.3, 0.9, 1.2, 2.5, 17.}) {
    const double t = tau * h0 / c0;
    const auto p = acoustic_wall_pressure(ys, t, h0, c0, pJ);
    const int N = static_cast<int>(std::clamp(400. / tau, 4000., 400000.));
    for (std::size_t j = 0; j < ys.size(); ++j) {
      double S = 0., mean = 0.;
      int count = 0;
      for (int n = 0; n < N; ++n) {
        const double k = (n + 0.5) * pi / h0;
        S += ((n % 2) ? -2. : 2.) / ((n + 0.5) * pi) * std::cyl_bessel_j(0., k * c0 * t) * std::cos(k * ys[j]);
        if (n >= N / 2) {
          mean += S;
          ++count;
        }
      }
      EXPECT_NEAR(p[j] / pJ, mean / count, 1e-11) << "y " << ys[j] << ", tau " << tau;
    }
  }
}

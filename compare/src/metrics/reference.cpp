/// \file reference.cpp
#include "impact/compare/reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace impact::compare {

double joukowsky(double rho0, double c0, double v0) noexcept { return rho0 * c0 * v0; }

TaitShock tait_stopping_shock(double rho0, double c0, double v0, double gamma) {
  if (!(rho0 > 0. && c0 > 0. && v0 >= 0. && gamma > 1.)) {
    throw std::invalid_argument("tait_stopping_shock: need rho0, c0 > 0, v0 >= 0, gamma > 1");
  }
  const double B = rho0 * c0 * c0 / gamma;
  // Mass: rho1 s = rho0 (s + v0); momentum: p1 = rho0 (s + v0) v0. Solve for s.
  auto f = [&](double s) {
    const double ratio = (s + v0) / s;
    return B * (std::pow(ratio, gamma) - 1.) - rho0 * (s + v0) * v0;
  };
  double lo = 0.5 * c0, hi = 2. * c0;  // f(lo) > 0 > f(hi) for weak shocks
  if (v0 == 0.) return {0., rho0, c0};
  while (f(lo) < 0.) lo *= 0.5;
  while (f(hi) > 0.) hi *= 2.;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0. ? lo : hi) = mid;
  }
  const double s = 0.5 * (lo + hi);
  return {rho0 * (s + v0) * v0, rho0 * (s + v0) / s, s};
}

TaitShock linear_stopping_shock(double rho0, double c0, double v0) {
  if (!(rho0 > 0. && c0 > 0. && v0 >= 0.)) throw std::invalid_argument("linear_stopping_shock: need rho0, c0 > 0, v0 >= 0");
  const double s = 0.5 * (-v0 + std::sqrt(v0 * v0 + 4. * c0 * c0));
  return {rho0 * (s + v0) * v0, rho0 * (s + v0) / s, s};
}

double acoustic_wall_pressure(double y, double t, double h0, double c0, double pJ) {
  return acoustic_wall_pressure(std::vector<double>{y}, t, h0, c0, pJ).front();
}

std::vector<double> acoustic_wall_pressure(const std::vector<double>& ys, double t, double h0,
                                           double c0, double pJ) {
  std::vector<double> p(ys.size(), 0.);
  const double pi = std::numbers::pi;
  if (t <= 0.) {  // the series sums to 1 on 0 <= y < h0
    for (std::size_t k = 0; k < ys.size(); ++k) p[k] = ys[k] < h0 ? pJ : 0.;
    return p;
  }
  // The terms decay like n^-3/2 with an oscillating sign; averaging the partial
  // sums over the second half of the range cancels the oscillating tail.
  const double tau = c0 * t / h0;
  const int N = static_cast<int>(std::clamp(400. / tau, 4000., 400000.));
  // cos(k_n y) by rotation from one term to the next (k_{n+1} - k_n = pi / h0),
  // computed afresh every kReseed terms so the rounding cannot build up.
  constexpr int kReseed = 256;
  const std::size_t J = ys.size();
  std::vector<double> S(J, 0.), mean(J, 0.), c(J), sn(J), cd(J), sd(J);
  for (std::size_t j = 0; j < J; ++j) {
    cd[j] = std::cos(pi * ys[j] / h0);
    sd[j] = std::sin(pi * ys[j] / h0);
  }
  int count = 0;
  for (int n = 0; n < N; ++n) {
    const double m = (n + 0.5) * pi;
    const double k = m / h0;
    const double aJ = ((n % 2) ? -2. : 2.) / m * std::cyl_bessel_j(0., k * c0 * t);
    if (n % kReseed == 0) {
      for (std::size_t j = 0; j < J; ++j) {
        c[j] = std::cos(k * ys[j]);
        sn[j] = std::sin(k * ys[j]);
      }
    }
    for (std::size_t j = 0; j < J; ++j) {
      S[j] += aJ * c[j];
      if (n >= N / 2) mean[j] += S[j];
      const double cn = c[j] * cd[j] - sn[j] * sd[j];
      sn[j] = sn[j] * cd[j] + c[j] * sd[j];
      c[j] = cn;
    }
    if (n >= N / 2) ++count;
  }
  for (std::size_t j = 0; j < ys.size(); ++j) p[j] = ys[j] < h0 ? pJ * mean[j] / count : 0.;
  return p;
}

double pressure_impulse(double y, double h0, double rho0, double v0) {
  if (y >= h0) return 0.;
  const double pi = std::numbers::pi;
  double S = 0.;
  // Terms fall as n^-2: 2e5 terms leave < 1e-6 relative.
  for (int n = 0; n < 200000; ++n) {
    const double m = (n + 0.5) * pi;
    S += ((n % 2) ? -2. : 2.) * std::cos(m * y / h0) / (m * m);
  }
  return rho0 * v0 * h0 * S;
}

double wall_impulse(double h0, double rho0, double v0) {
  // Integral over 0..h0 of cos(k_n y) is (-1)^n / k_n: the series of 2 / m^3.
  const double pi = std::numbers::pi;
  double S = 0.;
  for (int n = 0; n < 100000; ++n) {
    const double m = (n + 0.5) * pi;
    S += 2. / (m * m * m);
  }
  return rho0 * v0 * h0 * h0 * S;
}

double impulse_surface_speed(double x, double h0, double v0) {
  const double pi = std::numbers::pi;
  return 2. * v0 / pi * std::log(1. / std::tanh(pi * x / (4. * h0)));
}

double bore_inflow_speed(double h0, double h1, double g) noexcept {
  return (h1 - h0) * std::sqrt(g * (h1 + h0) / (2. * h1 * h0));
}

Bore reflected_bore(double h0, double v0, double g, double rho0) {
  if (!(h0 > 0. && v0 > 0. && g > 0.)) throw std::invalid_argument("reflected_bore: need h0, v0, g > 0");
  double lo = h0, hi = 2. * h0;
  while (bore_inflow_speed(h0, hi, g) < v0) hi *= 2.;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (bore_inflow_speed(h0, mid, g) < v0 ? lo : hi) = mid;
  }
  Bore b;
  b.h1 = 0.5 * (lo + hi);
  b.speed = h0 * v0 / (b.h1 - h0);
  b.wall_pressure = rho0 * g * b.h1;
  b.wall_force = 0.5 * rho0 * g * b.h1 * b.h1;
  return b;
}

}  // namespace impact::compare

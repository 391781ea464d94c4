/// \file observables.cpp
#include "impact/sph/observables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace impact::sph {

ProbeReading probe(const Particles& P, const CellList& cells, const Kernel& W, Real px,
                   Real py) {
  Real sw = 0., sp = 0.;
  cells.for_each_near(px, py, W.support(), -1, P.x, P.y, [&](std::int32_t j, Real, Real, Real r2) {
    if (P.kind[j] != Kind::fluid) return;
    const Real w = W.W(std::sqrt(r2)) * P.mass[j] / P.rho[j];
    sw += w;
    sp += w * P.p[j];
  });
  return {sw > 0. ? sp / sw : std::numeric_limits<Real>::quiet_NaN(), sw};
}

FieldPeak field_peak(const Particles& P) {
  FieldPeak f;
  f.p = std::numeric_limits<Real>::lowest();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == Kind::fluid && P.p[i] > f.p) f = {P.p[i], P.x[i], P.y[i]};
  }
  return f;
}

Energy energy(const Particles& P, const Tait& eos, Real g) {
  Real kinetic = 0., potential = 0., elastic = 0.;
  const auto n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(static) reduction(+ : kinetic, potential, elastic)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const Real m = P.mass[i];
    kinetic += 0.5 * m * (P.u[i] * P.u[i] + P.v[i] * P.v[i]);
    potential += m * g * P.y[i];
    elastic += m * eos.specific_energy(P.rho[i]);
  }
  return {kinetic, potential, elastic};
}

Vec2 momentum(const Particles& P) {
  Vec2 m = Vec2::Zero();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == Kind::fluid) m += P.mass[i] * Vec2(P.u[i], P.v[i]);
  }
  return m;
}

}  // namespace impact::sph

namespace impact::sph {

Real runup(const Particles& P, Real L, Real band) {
  Real top = 0.;
  const auto n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(static) reduction(max : top)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::fluid && P.x[i] >= L - band) top = std::max(top, P.y[i] + 0.5 * band);
  }
  return top;
}

Real runup_thick(const Particles& P, Real L, Real d0, std::vector<std::uint8_t>& rows) {
  // Each row's two bits: fluid in the wall's band (1), in the next one (2).
  const auto n = static_cast<std::ptrdiff_t>(P.size());
  Real top = 0.;
#pragma omp parallel for schedule(static) reduction(max : top)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::fluid && P.x[i] >= L - 2. * d0 && P.y[i] >= 0.) top = std::max(top, P.y[i]);
  }
  const auto nrows = static_cast<std::size_t>(top / d0) + 1;
  if (rows.size() < nrows) rows.resize(nrows);
  std::fill(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(nrows), std::uint8_t{0});
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid || P.x[i] < L - 2. * d0 || P.y[i] < 0.) continue;
    rows[static_cast<std::size_t>(P.y[i] / d0)] |= static_cast<std::uint8_t>(P.x[i] >= L - d0 ? 1 : 2);
  }
  for (std::size_t k = nrows; k-- > 0;)
    if (rows[k] == 3) return static_cast<Real>(k + 1) * d0;
  return 0.;
}

Real area_at_floor(const Particles& P, Real p_floor) {
  // The floor clamps p to p_floor exactly; a relative margin takes the rounding.
  const Real at = p_floor + 1e-9 * std::abs(p_floor);
  Real area = 0.;
  const auto n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(static) reduction(+ : area)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::fluid && P.p[i] <= at) area += P.mass[i] / P.rho[i];
  }
  return area;
}

Real depth_at(const Particles& P, Real x, Real h) {
  // sum_i V_i w(x_i - x), w the 1D cubic B-spline of smoothing length h
  // (support 2h, unit integral): the water volume per width near x, spread
  // smoothly so that particles crossing the gauge do not make it jump.
  const Real inv_h = 1. / h;
  Real depth = 0.;
  const auto n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(static) reduction(+ : depth)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const Real q = std::abs(P.x[i] - x) * inv_h;
    if (q >= 2.) continue;
    const Real w = q < 1. ? (2. / 3. - q * q + 0.5 * q * q * q) : (2. - q) * (2. - q) * (2. - q) / 6.;
    depth += P.mass[i] / P.rho[i] * w * inv_h;
  }
  return depth;
}

Compressibility compressibility(const Particles& P, Real c0, Real rho0) {
  Real v2 = 0., drho = 0.;
  const auto n = static_cast<std::ptrdiff_t>(P.size());
#pragma omp parallel for schedule(static) reduction(max : v2, drho)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    v2 = std::max(v2, P.u[i] * P.u[i] + P.v[i] * P.v[i]);
    drho = std::max(drho, std::abs(P.rho[i] / rho0 - 1.));
  }
  return {std::sqrt(v2) / c0, drho};
}

}  // namespace impact::sph

/// \file checks.cpp
#include "impact/sph/checks.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "impact/scene/format.hpp"

namespace impact::sph {

namespace {
bool inside(const scene::Scene::Box& b, Real x, Real y) {
  return x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1;
}
}  // namespace

std::optional<Violation> check_fluid(const Particles& P, const scene::Checks& c, Real rho0,
                                     const scene::Scene::Box* box, int threads) {
  const auto n = static_cast<std::ptrdiff_t>(P.size());
  const Real lo = c.density_min * rho0, hi = c.density_max * rho0;
  std::ptrdiff_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first) num_threads(threads)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const bool finite = std::isfinite(P.x[i] + P.y[i] + P.u[i] + P.v[i] + P.log_rho[i] + P.p[i]);
    const bool ok = finite && P.rho[i] >= lo && P.rho[i] <= hi && (!box || inside(*box, P.x[i], P.y[i]));
    if (!ok && i < first) first = i;
  }
  if (first == n) return std::nullopt;
  const auto i = static_cast<std::size_t>(first);
  Violation v;
  v.index = i;
  if (!std::isfinite(P.x[i] + P.y[i] + P.u[i] + P.v[i] + P.log_rho[i] + P.p[i])) {
    v.what = "non-finite state (u " + number(P.u[i], 4) + ", v " + number(P.v[i], 4) + " m/s, rho " +
             number(P.rho[i], 6) + " kg/m3, p " + number(P.p[i], 4) + " Pa)";
  } else if (P.rho[i] < lo || P.rho[i] > hi) {
    v.what = "density " + number(P.rho[i] / rho0, 5) + " rho0 outside [" + number(c.density_min) + ", " +
             number(c.density_max) + "] rho0 ([checks] density_min, density_max)";
  } else {
    v.what = "left the domain box x in [" + number(box->x0) + ", " + number(box->x1) + "], y in [" +
             number(box->y0) + ", " + number(box->y1) + "] m ([checks] escape = \"stop\")";
  }
  return v;
}

std::optional<Violation> check_pairs(const Particles& P, const std::vector<Real>& r2min,
                                     Real min_distance, Real d0, int threads) {
  const auto n = static_cast<std::ptrdiff_t>(P.size());
  const Real lim2 = min_distance * min_distance * d0 * d0;
  std::ptrdiff_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first) num_threads(threads)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::fluid && r2min[i] < lim2 && i < first) first = i;
  }
  if (first == n) return std::nullopt;
  const auto i = static_cast<std::size_t>(first);
  return Violation{"a fluid neighbour at " + number(std::sqrt(r2min[i]) / d0, 6) + " d0, closer than " +
                       number(min_distance) + " d0 ([checks] pair_min: particles clumping)",
                   i};
}

std::vector<std::int32_t> outside(const Particles& P, const scene::Scene::Box& box) {
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == Kind::fluid && !inside(box, P.x[i], P.y[i])) out.push_back(static_cast<std::int32_t>(i));
  }
  return out;
}

}  // namespace impact::sph

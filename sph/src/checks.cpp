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
bool finite_state(const Particles& P, std::size_t i) {
  return std::isfinite(P.x[i] + P.y[i] + P.u[i] + P.v[i] + P.log_rho[i] + P.p[i]);
}
}  // namespace

std::optional<Violation> check_state(const Particles& P, const scene::Checks& c, Real rho0, Real d0,
                                     const scene::Scene::Box* box, const std::vector<Real>* r2min,
                                     int threads) {
  const auto n = static_cast<std::ptrdiff_t>(P.size());
  const Real lo = c.density_min * rho0, hi = c.density_max * rho0;
  const Real lim2 = c.pair_min * c.pair_min * d0 * d0;
  const Real* r2 = r2min ? r2min->data() : nullptr;
  std::ptrdiff_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first) num_threads(threads)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const bool close = r2 && r2[i] < lim2;
    if (P.kind[i] != Kind::fluid) {
      if (close && i < first) first = i;
      continue;
    }
    const bool ok = finite_state(P, static_cast<std::size_t>(i)) && !close && P.rho[i] >= lo && P.rho[i] <= hi &&
                    (!box || inside(*box, P.x[i], P.y[i]));
    if (!ok && i < first) first = i;
  }
  if (first == n) return std::nullopt;
  const auto i = static_cast<std::size_t>(first);
  Violation v;
  v.index = i;
  if (!finite_state(P, i)) {
    v.what = "non-finite state (u " + number(P.u[i], 4) + ", v " + number(P.v[i], 4) + " m/s, rho " +
             number(P.rho[i], 6) + " kg/m3, p " + number(P.p[i], 4) + " Pa)";
  } else if (r2 && r2[i] < lim2) {
    v.what = "a neighbour at " + number(std::sqrt(r2[i]) / d0, 6) + " d0, closer than " + number(c.pair_min) +
             " d0 ([checks] pair_min: particles clumping)";
  } else if (P.rho[i] < lo || P.rho[i] > hi) {
    v.what = "density " + number(P.rho[i] / rho0, 5) + " rho0 outside [" + number(c.density_min) + ", " +
             number(c.density_max) + "] rho0 ([checks] density_min, density_max)";
  } else {
    v.what = "left the domain box x in [" + number(box->x0) + ", " + number(box->x1) + "], y in [" +
             number(box->y0) + ", " + number(box->y1) + "] m ([checks] escape = \"stop\")";
  }
  return v;
}

std::vector<std::int32_t> outside(const Particles& P, const scene::Scene::Box& box) {
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == Kind::fluid && !inside(box, P.x[i], P.y[i])) out.push_back(static_cast<std::int32_t>(i));
  }
  return out;
}

}  // namespace impact::sph

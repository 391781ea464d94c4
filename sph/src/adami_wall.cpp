/// \file adami_wall.cpp
#include "impact/sph/adami_wall.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace impact::sph {

void AdamiWall::build(const Particles& P, const CellList& cells, Real radius) {
  walls_.clear();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_water(P.kind[i])) walls_.push_back(static_cast<std::int32_t>(i));
  }
  first_.assign(walls_.size() + 1, 0);
  fluid_.clear();
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const std::int32_t w = walls_[k];
    cells.for_each_near(P.x[w], P.y[w], radius, w, P.x, P.y, [&](std::int32_t j, Real, Real, Real) {
      if (is_water(P.kind[j])) fluid_.push_back(j);  // the inflow buffer is water the bed sees too
    });
    first_[k + 1] = static_cast<std::int64_t>(fluid_.size());
  }
}

void AdamiWall::update(Particles& P, const Kernel& W, const Tait& eos, Real g, Real p_floor,
                       int threads) const {
  const auto n = static_cast<std::ptrdiff_t>(walls_.size());
  const Real r2max = W.support() * W.support();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const std::int32_t w = walls_[k];
    const Real xw = P.x[w], yw = P.y[w];
    Real sw = 0., sp = 0., sh = 0., su = 0., sv = 0.;
    for (std::int64_t m = first_[k]; m < first_[k + 1]; ++m) {
      const std::int32_t j = fluid_[m];
      const Real dx = xw - P.x[j], dy = yw - P.y[j];
      const Real r2 = dx * dx + dy * dy;
      if (r2 >= r2max) continue;
      const Real Wk = W.W(std::sqrt(r2));
      sw += Wk;
      sp += P.p[j] * Wk;
      // g . (x_w - x_f) with g = (0, -g): -g (y_w - y_f) = -g dy
      sh += P.rho[j] * (-g * dy) * Wk;
      su += P.u[j] * Wk;
      sv += P.v[j] * Wk;
    }
    Real pw = 0., uw = 0., vw = 0.;
    if (sw > 0.) {
      pw = std::max((sp + sh) / sw, p_floor);
      const Real ub = su / sw, vb = sv / sw;
      const Real nxw = P.nx[w], nyw = P.ny[w];
      const Real un = ub * nxw + vb * nyw;
      if (nxw != 0. || nyw != 0.) {
        uw = ub - un * nxw;
        vw = vb - un * nyw;
      }
    }
    P.p[w] = pw;
    P.rho[w] = eos.density(pw);
    P.log_rho[w] = std::log(P.rho[w]);
    P.u[w] = uw;
    P.v[w] = vw;
  }
}

}  // namespace impact::sph

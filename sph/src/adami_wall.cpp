/// \file adami_wall.cpp
#include "impact/sph/adami_wall.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace impact::sph {

void adami_wall_state(Particles& P, const CellList& cells, const CubicSpline& W, const Tait& eos,
                      Real g, int threads) {
  const auto n = static_cast<std::ptrdiff_t>(P.size());
  const Real radius = W.support();
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
  for (std::ptrdiff_t w = 0; w < n; ++w) {
    if (P.kind[w] == Kind::fluid) continue;
    Real sw = 0., sp = 0., sh = 0., su = 0., sv = 0.;
    cells.for_each_near(P.x[w], P.y[w], radius, static_cast<std::int32_t>(w), P.x, P.y,
                        [&](std::int32_t j, Real, Real dy, Real r2) {
                          if (P.kind[j] != Kind::fluid) return;
                          const Real Wk = W.W(std::sqrt(r2));
                          sw += Wk;
                          sp += P.p[j] * Wk;
                          // g . (x_w - x_f) with g = (0, -g): -g (y_w - y_f) = -g dy
                          sh += P.rho[j] * (-g * dy) * Wk;
                          su += P.u[j] * Wk;
                          sv += P.v[j] * Wk;
                        });
    Real pw = 0., uw = 0., vw = 0.;
    if (sw > 0.) {
      pw = (sp + sh) / sw;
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

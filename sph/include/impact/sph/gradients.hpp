/// \file gradients.hpp
/// \brief The renormalised gradients of pressure and velocity (Randles &
///        Libersky 1996; the delta-SPH's density gradient, Antuono et al.
///        2010) that the reconstructed Riemann terms read: one pass over the
///        pairs of water particles, then a 2 x 2 solve per particle:
///          grad f_a = M_a^-1 sum_b V_b (f_b - f_a) grad_a W_ab,
///          M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab,
///        exact for a linear field wherever M_a can be inverted (at a free
///        surface and beside a wall too, where the kernel's support is cut).
///        Boundary particles take no part: their state is not the fluid's.
#pragma once

#include <cstdint>
#include <vector>

#include "impact/sph/kernel.hpp"
#include "impact/sph/particles.hpp"
#include "impact/sph/terms.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief The sums of one particle's gradients.
struct GradSum {
  Real mxx = 0., mxy = 0., myy = 0.;  ///< M (symmetric: -F V_b r r^T)
  Real px = 0., py = 0.;              ///< sum_b V_b (p_b - p_a) grad_a W_ab [Pa/m]
  Real ux = 0., uy = 0.;              ///< the same of u [1/s]
  Real vx = 0., vy = 0.;              ///< the same of v [1/s]

  /// Adds V q: q one pair's nine products, in the fields' order.
  void add(Real V, const Real (&q)[9]) noexcept {
    mxx += V * q[0], mxy += V * q[1], myy += V * q[2];
    px += V * q[3], py += V * q[4];
    ux += V * q[5], uy += V * q[6];
    vx += V * q[7], vy += V * q[8];
  }
  GradSum& operator+=(const GradSum& o) noexcept {
    add(1., {o.mxx, o.mxy, o.myy, o.px, o.py, o.ux, o.uy, o.vx, o.vy});
    return *this;
  }
};

/// \brief A pair visitor (`PairList::for_each_pair`) of the gradient sums,
///        both particles of a pair at once (zeroed beforehand).
///
/// A particle's pairs are gathered into batches (structures of arrays) whose
/// products are formed in one vectorised loop, then added to both particles
/// in the pairs' order, so that the sums do not depend on the thread count.
class GradientVisitor {
 public:
  static constexpr int kBatch = 32;

  GradientVisitor(const PairSide* sides, const Kind* kind, const Kernel& W, GradSum* out) noexcept
      : sides_(sides), kind_(kind), W_(W), out_(out) {}

  struct Acc {
    GradSum s;
    PairSide a;
    bool water;
    int n;
    alignas(64) std::int32_t j[kBatch];
    alignas(64) Real rx[kBatch];
    alignas(64) Real ry[kBatch];
    alignas(64) Real r2[kBatch];
    alignas(64) Real p[kBatch];
    alignas(64) Real u[kBatch];
    alignas(64) Real v[kBatch];
    alignas(64) Real vol[kBatch];
  };
  [[nodiscard]] Acc begin(std::int32_t i) const noexcept {
    Acc acc;
    acc.s = GradSum{};
    acc.a = sides_[i];
    acc.water = is_water(kind_[i]);
    acc.n = 0;
    return acc;
  }

  void pair(Acc& acc, std::int32_t j, Real rx, Real ry, Real r2) const noexcept {
    if (!acc.water || !is_water(kind_[j]) || r2 == 0.) return;
    const PairSide& b = sides_[j];
    const int k = acc.n;
    acc.j[k] = j;
    acc.rx[k] = rx;
    acc.ry[k] = ry;
    acc.r2[k] = r2;
    acc.p[k] = static_cast<Real>(b.p());
    acc.u[k] = static_cast<Real>(b.u);
    acc.v[k] = static_cast<Real>(b.v);
    acc.vol[k] = static_cast<Real>(b.vol);
    if (++acc.n == kBatch) flush(acc);
  }

  void end(std::int32_t i, Acc& acc) const noexcept {
    flush(acc);
    out_[i] += acc.s;
  }

  /// The gradients from the sums: zero where det M is below `min_det` (M is
  /// the identity with the kernel's full support; a particle with few
  /// neighbours, in spray, cannot form them).
  [[nodiscard]] static PairGrad solve(const GradSum& s, Real min_det) noexcept {
    const Real det = s.mxx * s.myy - s.mxy * s.mxy;
    PairGrad g;
    if (!(det > min_det)) return g;
    const Real ixx = s.myy / det, ixy = -s.mxy / det, iyy = s.mxx / det;
    auto apply = [&](Real x, Real y, PairReal& ox, PairReal& oy) {
      ox = static_cast<PairReal>(ixx * x + ixy * y);
      oy = static_cast<PairReal>(ixy * x + iyy * y);
    };
    apply(s.px, s.py, g.px, g.py);
    apply(s.ux, s.uy, g.ux, g.uy);
    apply(s.vx, s.vy, g.vx, g.vy);
    return g;
  }

 private:
  /// The batch: each pair's products F (x) r and F (f_b - f_a) r in one
  /// vectorised loop, then a's sums (times V_b) and b's (times V_a) in the
  /// pairs' order: V_b (f_b - f_a) grad_a W_ab for a, and for b
  /// V_a (f_a - f_b) grad_b W_ba, the same product.
  void flush(Acc& acc) const noexcept {
    const int n = acc.n;
    if (n == 0) return;
    acc.n = 0;
    alignas(64) Real q[9][kBatch];
    const Real pa = static_cast<Real>(acc.a.p()), ua = static_cast<Real>(acc.a.u), va = static_cast<Real>(acc.a.v);
    const Kernel W = W_;
#pragma GCC ivdep
    for (int k = 0; k < n; ++k) {
      const Real r = std::sqrt(acc.r2[k]);
      const Real F = W.F(r, 1. / r);
      const Real fx = F * acc.rx[k], fy = F * acc.ry[k];
      const Real dp = acc.p[k] - pa, du = acc.u[k] - ua, dv = acc.v[k] - va;
      q[0][k] = -fx * acc.rx[k];
      q[1][k] = -fx * acc.ry[k];
      q[2][k] = -fy * acc.ry[k];
      q[3][k] = dp * fx;
      q[4][k] = dp * fy;
      q[5][k] = du * fx;
      q[6][k] = du * fy;
      q[7][k] = dv * fx;
      q[8][k] = dv * fy;
    }
    GradSum s = acc.s;
    const Real Va = static_cast<Real>(acc.a.vol);
    for (int k = 0; k < n; ++k) {
      const Real qk[9] = {q[0][k], q[1][k], q[2][k], q[3][k], q[4][k], q[5][k], q[6][k], q[7][k], q[8][k]};
      s.add(acc.vol[k], qk);
      out_[acc.j[k]].add(Va, qk);
    }
    acc.s = s;
  }

  const PairSide* sides_;
  const Kind* kind_;
  const Kernel& W_;
  GradSum* out_;
};

}  // namespace impact::sph

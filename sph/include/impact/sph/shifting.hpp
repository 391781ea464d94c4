/// \file shifting.hpp
/// \brief Particle shifting of the delta-plus SPH of Sun, Colagrossi, Marrone,
///        Antuono & Zhang (2017, CMAME 315), eq. (20) with its anti-clumping
///        weight: after each step a fluid particle in tension (p < 0, where
///        the tensile instability clumps particles; the solver leaves the
///        compressed impact front as the scheme makes it) moves by
///
///          dr_a = -4 h U dt sum_b [1 + R (W_ab / W(d0))^n] V_b grad_a W_ab,
///
///        R = 0.2, n = 4, U the scene's impact speed (their CFL Ma (2h)^2 with
///        CFL = c0 dt / h, Ma = U / c0), capped at `max_step` per step. The
///        sum runs over fluid and wall particles, so a wall is "full" and
///        nothing is pushed into it. Where the particle's neighbourhood is
///        open (div r = -sum_b V_b r_ab . grad_a W_ab below `surface_divr`;
///        2 inside the fluid in 2D) the particle sits at a free surface and is
///        not shifted; below `near_surface_divr` it is shifted along the
///        surface only (the part along n = -sum_b V_b grad_a W_ab / |...| is
///        removed), so that the surface neither diffuses outwards nor crowds.
///        With `surface_anticlumping` a free-surface particle moves by the
///        anti-clumping part of its neighbours closer than d0 alone.
///
///        The density follows the move to first order (Lind et al. 2012):
///        rho_a += dr_a . grad rho_a, grad rho_a = sum_b V_b (rho_b - rho_a)
///        grad_a W_ab, so that a physical density gradient (a compression
///        front) is not smeared by the shift. Velocity and pressure are
///        carried as they are (the shift is a small fraction of d0 per step).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "impact/sph/kernel.hpp"
#include "impact/sph/terms.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief The sums of the shift of one particle.
struct alignas(64) ShiftSum {
  Real gx = 0., gy = 0.;    ///< sum_b [1 + R (W/W(d0))^n] V_b grad_a W_ab [1/m]
  Real nx = 0., ny = 0.;    ///< sum_b V_b grad_a W_ab [1/m] (minus the surface normal)
  Real rx = 0., ry = 0.;    ///< sum_b V_b (rho_b - rho_a) grad_a W_ab [kg/m4]
  Real divr = 0.;           ///< -sum_b V_b r_ab . grad_a W_ab [-]
  Real cx = 0., cy = 0.;    ///< sum_b R max((W/W(d0))^n - 1, 0) V_b grad_a W_ab [1/m]: neighbours closer than d0
};

/// \brief div r of a particle of a square lattice (spacing d0, volume d0^2)
///        in row k below the top row of a flat free surface (k < 0: inside,
///        the whole kernel in the fluid).
[[nodiscard]] inline Real lattice_divr(const Kernel& W, Real d0, int k) noexcept {
  const int m = static_cast<int>(std::ceil(W.support() / d0)) + 1;
  Real divr = 0.;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= (k < 0 ? m : k); ++j) {  // j rows above the particle
      if (i == 0 && j == 0) continue;
      const Real r = d0 * std::hypot(static_cast<Real>(i), static_cast<Real>(j));
      if (r < W.support()) divr -= d0 * d0 * r * r * W.F(r);
    }
  return divr;
}

/// \brief The div r below which a particle is near a free surface: halfway
///        between the lattice's inside value and the largest value of the
///        rows whose kernel reaches past a flat surface (rows k with
///        (k + 1) d0 < 2h below the top row). Those rows sense the missing
///        fluid above as a concentration gradient and a full shift would
///        move them up into the gap; shifted along the surface only, they
///        leave the water's height alone. (Wendland C2 at h = 2 d0: rows
///        0-2 at 1.18, 1.63, 1.94 against 2.00 inside, threshold 1.97; the
///        cubic spline at 1.3 d0: 1.28, 1.90 against 2.02, threshold 1.96.)
[[nodiscard]] inline Real near_surface_divr(const Kernel& W, Real d0) noexcept {
  Real deepest = 0.;
  for (int k = 0; (k + 1) * d0 < W.support(); ++k) deepest = std::max(deepest, lattice_divr(W, d0, k));
  return 0.5 * (deepest + lattice_divr(W, d0, -1));
}

/// \brief The shifting term: its constants, what one pair adds to the sums,
///        and a pair visitor of the sums alone.
struct ParticleShifting {
  Real coeff;          ///< 4 h U [m2/s]
  Real inv_w_d0;       ///< 1 / W(d0)
  Real R = 0.2;        ///< anti-clumping strength
  Real surface_divr = 1.5;  ///< div r below this: a free-surface particle, not shifted
  Real near_surface_divr = 1.9;  ///< div r below this: near a free surface, shifted along it only
  Real max_step;       ///< largest shift per step [m]
  /// A free-surface particle moves by the anti-clumping part alone, from the
  /// neighbours closer than d0 (the cx, cy sum): a thin sheet or a spray has
  /// no bulk pressure to keep two particles apart, and the kernel's gradient
  /// vanishes between coincident ones. Off: a free-surface particle stays put.
  bool surface_anticlumping = false;

  /// What the pair {a, b} adds to a's sums (into sa) and to b's (into sb);
  /// W, F the kernel and (dW/dr)/r at the pair's distance.
  void add(const PairSide& a, const PairSide& b, Real rx, Real ry, Real r2, Real W, Real F, ShiftSum& sa,
           ShiftSum& sb) const noexcept {
    const Real w = W * inv_w_d0;
    const Real w2 = w * w;
    const Real f = (1. + R * w2 * w2) * F;
    const Real drho = b.rho - a.rho;
    sa.gx += b.vol * f * rx;  // grad_a W_ab = r_ab F
    sa.gy += b.vol * f * ry;
    sa.nx += b.vol * F * rx;
    sa.ny += b.vol * F * ry;
    sa.rx += b.vol * drho * F * rx;
    sa.ry += b.vol * drho * F * ry;
    sa.divr -= b.vol * r2 * F;
    const Real c = R * std::max(w2 * w2 - 1., 0.) * F;  // 0 from d0 on
    sa.cx += b.vol * c * rx;
    sa.cy += b.vol * c * ry;
    sb.cx -= a.vol * c * rx;
    sb.cy -= a.vol * c * ry;
    sb.gx -= a.vol * f * rx;  // grad_b W_ba = -r_ab F
    sb.gy -= a.vol * f * ry;
    sb.nx -= a.vol * F * rx;
    sb.ny -= a.vol * F * ry;
    sb.rx += a.vol * drho * F * rx;  // (rho_a - rho_b) (-r_ab F)
    sb.ry += a.vol * drho * F * ry;
    sb.divr -= a.vol * r2 * F;
  }

  /// The sums as a part of another pair visitor (`RatesVisitor`): per-particle
  /// accumulation into `out` (zeroed beforehand).
  struct Sums {
    const ParticleShifting* term;
    const Kernel* W;
    ShiftSum* out;
    struct Acc {
      ShiftSum sum;
    };
    void pair(Acc& acc, std::int32_t j, const PairSide& a, const PairSide& b, Real rx, Real ry, Real r2, Real r,
              Real F) const noexcept {
      term->add(a, b, rx, ry, r2, W->W(r), F, acc.sum, out[j]);
    }
    void end(std::int32_t i, const Acc& acc) const noexcept {
      ShiftSum& o = out[i];
      o.gx += acc.sum.gx;
      o.gy += acc.sum.gy;
      o.nx += acc.sum.nx;
      o.ny += acc.sum.ny;
      o.rx += acc.sum.rx;
      o.ry += acc.sum.ry;
      o.divr += acc.sum.divr;
      o.cx += acc.sum.cx;
      o.cy += acc.sum.cy;
    }
  };

  /// The pair visitor (`PairList::for_each_pair`) of the sums alone.
  class Visitor {
   public:
    Visitor(const ParticleShifting& s, const PairSide* sides, const Kernel& W, ShiftSum* out)
        : sums_{&s, &W, out}, sides_(sides), W_(W) {}

    struct Acc {
      PairSide a;
      Sums::Acc acc;
    };
    [[nodiscard]] Acc begin(std::int32_t i) const noexcept { return {sides_[i], {}}; }

    void pair(Acc& acc, std::int32_t j, Real rx, Real ry, Real r2) const noexcept {
      if (r2 == 0.) return;
      const Real r = std::sqrt(r2);
      sums_.pair(acc.acc, j, acc.a, sides_[j], rx, ry, r2, r, W_.F(r, 1. / r));
    }
    void end(std::int32_t i, const Acc& acc) const noexcept { sums_.end(i, acc.acc); }

   private:
    Sums sums_;
    const PairSide* sides_;
    const Kernel& W_;
  };

  /// The shift of a particle over a step dt from its sums (0 at a free surface).
  void shift(const ShiftSum& s, Real dt, Real& dx, Real& dy) const noexcept {
    dx = dy = 0.;
    if (s.divr < surface_divr) {
      if (!surface_anticlumping) return;
      dx = -coeff * dt * s.cx;
      dy = -coeff * dt * s.cy;
    } else {
      dx = -coeff * dt * s.gx;
      dy = -coeff * dt * s.gy;
    }
    if (s.divr >= surface_divr && s.divr < near_surface_divr) {
      const Real n2 = s.nx * s.nx + s.ny * s.ny;
      if (n2 > 0.) {
        const Real along = (dx * s.nx + dy * s.ny) / n2;
        dx -= along * s.nx;
        dy -= along * s.ny;
      }
    }
    const Real d2 = dx * dx + dy * dy;
    if (d2 > max_step * max_step) {
      const Real k = max_step / std::sqrt(d2);
      dx *= k;
      dy *= k;
    }
  }
};

}  // namespace impact::sph

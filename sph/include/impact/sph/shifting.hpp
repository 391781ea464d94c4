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
///        not shifted; near one it is shifted along the surface only (the
///        part along n = -sum_b V_b grad_a W_ab / |...| is removed), so that
///        the surface neither diffuses outwards nor crowds. Near: with
///        every particle shifted, within the kernel's reach of a free-surface
///        particle (`NearSurface`, Sun et al.'s vicinity), so that no row
///        whose kernel sees the gap above the surface is drawn up into it
///        and still water keeps its height; with particles in tension only,
///        div r below `near_surface_divr`.
///        With `surface_anticlumping` a free-surface particle moves by the
///        anti-clumping part of its neighbours closer than d0 alone.
///
///        With particles in tension only, their sums are gathered at the
///        step's end from each one's neighbours (`gather`), and no other
///        particle's are formed; with every particle shifted they ride on the
///        corrector's pair pass (`add`, both particles of a pair at once).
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

/// \brief The shifting term: its constants, what one pair adds to the sums,
///        and a pair visitor of the sums alone.
struct ParticleShifting {
  Real coeff;          ///< 4 h U [m2/s]
  Real inv_w_d0;       ///< 1 / W(d0)
  Real R = 0.2;        ///< anti-clumping strength
  Real surface_divr = 1.5;  ///< div r below this: a free-surface particle, not shifted
  /// div r below this: near a free surface (shifting in tension only; with
  /// every particle shifted, `NearSurface` marks them instead)
  Real near_surface_divr = 1.9;
  Real max_step;       ///< largest shift per step [m]
  /// A free-surface particle moves by the anti-clumping part alone, from the
  /// neighbours closer than d0 (the cx, cy sum): a thin sheet or a spray has
  /// no bulk pressure to keep two particles apart, and the kernel's gradient
  /// vanishes between coincident ones. Off: a free-surface particle stays put.
  bool surface_anticlumping = false;

  /// The pair's anti-clumping weights: f = (1 + R w^4) F and, from the
  /// neighbours closer than d0 only, c = R max(w^4 - 1, 0) F (w = W / W(d0)).
  struct Weights {
    Real f, c;
  };
  /// One neighbour's part of a particle's sums but for r from the
  /// neighbour to the particle: the factor of r (or, for div r, of F) in
  /// each sum. A function of the pair's scalars alone, so that a batch of
  /// pairs computes them in one vectorised loop.
  struct Factors {
    Real f, n, rho, divr, c;
  };
  /// The factors of a neighbour of volume `vol` and density `drho` above the
  /// particle's, with the pair's weights, |r|^2 and F.
  [[nodiscard]] static Factors factors(Real vol, Real drho, const Weights& k, Real r2, Real F) noexcept {
    return {vol * k.f, vol * F, vol * drho * F, vol * r2, vol * k.c};
  }
  /// What the pair {a, b} adds to a's sums (into sa) and to b's (into sb);
  /// W, F the kernel and (dW/dr)/r at the pair's distance.
  void add(const PairSide& a, const PairSide& b, Real rx, Real ry, Real r2, Real W, Real F, ShiftSum& sa,
           ShiftSum& sb) const noexcept {
    const Weights k = weights(W, F);
    const Real drho = b.rho - a.rho;
    accumulate(sa, factors(b.vol, drho, k, r2, F), F, rx, ry);
    accumulate(sb, factors(a.vol, -drho, k, r2, F), F, -rx, -ry);  // grad_b W_ba = -r_ab F
  }

  /// What b adds to a's sums alone, as `add` adds it into sa: the sums of a
  /// particle gathered from each of its neighbours in turn (the tension-only
  /// scope, where few particles are shifted).
  void gather(const PairSide& a, const PairSide& b, Real rx, Real ry, Real r2, Real W, Real F,
              ShiftSum& sa) const noexcept {
    accumulate(sa, factors(b.vol, b.rho - a.rho, weights(W, F), r2, F), F, rx, ry);
  }

  /// \brief The sums of one particle gathered from its neighbours in
  ///        batches: the kernel's W and F of a batch in one loop the
  ///        compiler vectorises, then added in the neighbours' order, as
  ///        `gather` adds them one at a time.
  class Gatherer {
   public:
    static constexpr int kBatch = 32;
    Gatherer(const ParticleShifting& term, const Kernel& W, const PairSide* sides, const PairSide& a) noexcept
        : term_(term), W_(W), sides_(sides), a_(a) {}
    /// Neighbour j at r = x_a - x_j (r2 > 0).
    void add(std::int32_t j, Real rx, Real ry, Real r2) noexcept {
      j_[n_] = j;
      rx_[n_] = rx;
      ry_[n_] = ry;
      r2_[n_] = r2;
      if (++n_ == kBatch) flush();
    }
    /// The sums of every neighbour added.
    [[nodiscard]] const ShiftSum& sum() noexcept {
      flush();
      return sum_;
    }

   private:
    void flush() noexcept {
      const Kernel W = W_;  // a local: what the loops read is hoisted
      alignas(64) Real r[kBatch], w[kBatch], f[kBatch];
      const int n = n_;
      for (int k = 0; k < n; ++k) r[k] = std::sqrt(r2_[k]);
      W.W(r, w, n);
      for (int k = 0; k < n; ++k) f[k] = W.F(r[k], 1. / r[k]);
      for (int k = 0; k < n; ++k) term_.gather(a_, sides_[j_[k]], rx_[k], ry_[k], r2_[k], w[k], f[k], sum_);
      n_ = 0;
    }
    const ParticleShifting& term_;
    const Kernel& W_;
    const PairSide* sides_;
    const PairSide& a_;
    ShiftSum sum_;
    int n_ = 0;
    alignas(64) std::int32_t j_[kBatch];
    alignas(64) Real rx_[kBatch], ry_[kBatch], r2_[kBatch];
  };

  /// The sums as a part of another pair visitor (`RatesVisitor`): per-particle
  /// accumulation into `out` (zeroed beforehand).
  struct Sums {
    const ParticleShifting* term;
    const Kernel* W;
    ShiftSum* out;
    struct Acc {
      ShiftSum sum;
    };
    /// The pair {a, j}: w, F the kernel and (dW/dr)/r at its distance.
    void pair(Acc& acc, std::int32_t j, const PairSide& a, const PairSide& b, Real rx, Real ry, Real r2, Real w,
              Real F) const noexcept {
      term->add(a, b, rx, ry, r2, w, F, acc.sum, out[j]);
    }
    /// The same with the pair's factors for a (fa) and for j (fb) formed beforehand.
    void pair(Acc& acc, std::int32_t j, const Factors& fa, const Factors& fb, Real F, Real rx,
              Real ry) const noexcept {
      accumulate(acc.sum, fa, F, rx, ry);
      accumulate(out[j], fb, F, -rx, -ry);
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
      sums_.pair(acc.acc, j, acc.a, sides_[j], rx, ry, r2, W_.W(r), W_.F(r, 1. / r));
    }
    void end(std::int32_t i, const Acc& acc) const noexcept { sums_.end(i, acc.acc); }

   private:
    Sums sums_;
    const PairSide* sides_;
    const Kernel& W_;
  };

  /// The pair's anti-clumping weights (see Weights).
  [[nodiscard]] Weights weights(Real W, Real F) const noexcept {
    const Real w = W * inv_w_d0;
    const Real w2 = w * w;
    return {(1. + R * w2 * w2) * F, R * std::max(w2 * w2 - 1., 0.) * F};
  }
  /// One neighbour's part of a particle's sums: its factors, F and r.
  static void accumulate(ShiftSum& s, const Factors& f, Real F, Real rx, Real ry) noexcept {
    s.gx += f.f * rx;  // grad W = r F
    s.gy += f.f * ry;
    s.nx += f.n * rx;
    s.ny += f.n * ry;
    s.rx += f.rho * rx;
    s.ry += f.rho * ry;
    s.divr -= f.divr * F;
    s.cx += f.c * rx;
    s.cy += f.c * ry;
  }

  /// Whether a particle is near a free surface by its div r alone.
  [[nodiscard]] bool near_by_divr(const ShiftSum& s) const noexcept { return s.divr < near_surface_divr; }

  /// The shift of a particle over a step dt from its sums (0 at a free
  /// surface, along the surface only where `near`).
  void shift(const ShiftSum& s, bool near, Real dt, Real& dx, Real& dy) const noexcept {
    dx = dy = 0.;
    if (s.divr < surface_divr) {
      if (!surface_anticlumping) return;
      dx = -coeff * dt * s.cx;
      dy = -coeff * dt * s.cy;
    } else {
      dx = -coeff * dt * s.gx;
      dy = -coeff * dt * s.gy;
    }
    if (s.divr >= surface_divr && near) {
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

/// \brief The pair visitor (`PairList::for_each_pair`, pairs within the
///        kernel's support) that marks, in `near` (zeroed beforehand), the
///        fluid particles with a free-surface fluid particle (div r below
///        `surface_divr`) among their neighbours.
class NearSurface {
 public:
  NearSurface(const ShiftSum* sums, const Kind* kind, Real surface_divr, std::uint8_t* near) noexcept
      : sums_(sums), kind_(kind), surface_divr_(surface_divr), near_(near) {}

  struct Acc {
    bool surface, near;
  };
  [[nodiscard]] Acc begin(std::int32_t i) const noexcept { return {surface(i), false}; }
  void pair(Acc& a, std::int32_t j, Real, Real, Real) const noexcept {
    a.near = a.near || surface(j);
    if (a.surface) near_[j] = 1;
  }
  void end(std::int32_t i, const Acc& a) const noexcept {
    if (a.near) near_[i] = 1;
  }

 private:
  [[nodiscard]] bool surface(std::int32_t i) const noexcept {
    return kind_[i] == Kind::fluid && sums_[i].divr < surface_divr_;
  }
  const ShiftSum* sums_;
  const Kind* kind_;
  Real surface_divr_;
  std::uint8_t* near_;
};

}  // namespace impact::sph

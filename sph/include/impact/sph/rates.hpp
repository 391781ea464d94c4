/// \file rates.hpp
/// \brief The rates of the SPH state (d(log rho)/dt, acceleration, the
///        time-step rate of eq. 8) as one pass over the pairs, summing the
///        terms a scene asks for.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>
#include <type_traits>
#include <vector>

#include "impact/sph/kernel.hpp"
#include "impact/sph/shifting.hpp"
#include "impact/sph/terms.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Rates of one particle.
struct alignas(32) Rate {
  Real dlr = 0.;          ///< d(log rho)/dt [1/s]
  Real ax = 0., ay = 0.;  ///< acceleration [m/s2]
  Real zeta = 0.;         ///< max_b |v_ab . x_ab| / |x_ab|^2 [1/s] (eq. 8 without h)
};

/// \brief Rates of every particle, indexed like the particle arrays.
using Rates = std::vector<Rate>;

/// \brief What a rate pass also sums for the particle shifting: nothing.
struct NoShiftSums {
  struct Acc {};
  void pair(Acc&, std::int32_t, const PairSide&, const PairSide&, Real, Real, Real, Real, Real) const noexcept {}  // rx, ry, r2, W, F
  void end(std::int32_t, const Acc&) const noexcept {}
};

/// \brief The wall as its particles' own state shows it (the paper's
///        boundary, and Adami's, whose state the solver sets before each pass).
struct SharedWall {
  static constexpr bool mirrors = false;
};

/// \brief The Riemann wall (Zhang, Hu & Adams 2017; as SPHinXsys applies it):
///        each fluid neighbour f sees the wall particle w with a state of its
///        own, mirrored from f's: the pressure p_w = p_f + rho_f g (y_f - y_w)
///        (f's pressure plus the hydrostatic head between them; for a wall
///        particle above f not below min(p_f, 0), so that the wall above a
///        free surface, whose mirror holds air, does not pull the surface to
///        it; at or above the cavitation floor), the density from it by the linearised EOS,
///        and f's velocity with its normal part reversed (free slip; at a
///        corner, which has no normal, the whole velocity). No average over
///        the fluid rows: each row meets the wall with its own pressure, so
///        rows cannot decouple through the wall.
struct MirrorWall {
  static constexpr bool mirrors = true;
  const Real* nx;  ///< wall normals, indexed like the particles
  const Real* ny;
  Real g;          ///< gravity along -y [m/s2] (0 without gravity)
  Real inv_c02;    ///< 1 / c0^2 [s2/m2]
  Real p_floor;    ///< [physics] pressure_floor (gauge), or -inf

  /// The wall particle `w` (index `iw`) as fluid side `f` sees it; `dy` = y_f - y_w.
  [[nodiscard]] PairSide seen_by(const PairSide& f, const PairSide& w, std::int32_t iw, Real dy_ab) const noexcept {
    using P = PairReal;
    PairSide s = w;
    const P nxw = static_cast<P>(nx[iw]), nyw = static_cast<P>(ny[iw]);
    if (nxw != P(0.) || nyw != P(0.)) {
      const P un = f.u * nxw + f.v * nyw;
      s.u = f.u - P(2.) * un * nxw;
      s.v = f.v - P(2.) * un * nyw;
    } else {
      s.u = -f.u;
      s.v = -f.v;
    }
    const P pf = f.p(), dy = static_cast<P>(dy_ab);
    // above the water the mirror holds air: no suction from wall particles
    // above f unless f itself is in tension
    const P head = pf + f.rho * static_cast<P>(g) * dy;
    const P p = std::max(dy < P(0.) ? std::max(head, std::min(pf, P(0.))) : head, static_cast<P>(p_floor));
    s.rho = f.rho + (p - pf) * static_cast<P>(inv_c02);
    s.inv_rho = P(1.) / s.rho;
    s.log_rho = f.log_rho + (s.rho - f.rho) * f.inv_rho;
    s.vol = w.mass * s.inv_rho;
    s.prr = p * s.inv_rho * s.inv_rho;
    return s;
  }
};

/// Whether a term acts on pairs of a fluid and a boundary particle alone
/// (`LennardJones`): such a term is left out of the batches, which hold
/// pairs of two fluid or two boundary particles only.
template <class T>
inline constexpr bool acts_on_wall_pairs_only = requires { requires T::wall_pairs_only; };

/// \brief The visitor of a pair loop (`CellList::for_each_pair`,
///        `PairList::for_each_pair`) that sums the terms `Terms...` of every
///        pair into `Rates` (zeroed beforehand), and with `Shift` =
///        `ParticleShifting::Sums` the shifting's sums of the same pairs.
///
/// Pairs of two boundary particles (which the solver's pair list leaves out
/// when boundary densities do not evolve) add to the boundary's density rate
/// only; coincident particles (r = 0) have no direction and are skipped.
///
/// The pairs of a particle are gathered into batches held as structures of
/// arrays (the neighbours' sides copied in), and the terms of a batch are
/// evaluated in one loop that the compiler vectorises; the sums are then
/// added in the pairs' order, so that every rate is the sum a pair-by-pair
/// visit makes up to round-off (the vector loop may fuse multiply-adds
/// where the scalar code does not). A pair of a fluid and a boundary particle, where
/// the Riemann wall gives the wall a state of its own or a wall-only term
/// acts, is visited on its own, in its place in that order.
template <class Wall, class Shift, class... Terms>
class RatesVisitor {
  static constexpr bool kWallPairsApart = Wall::mirrors || (acts_on_wall_pairs_only<Terms> || ...);
  static constexpr bool kShiftSums = !std::is_same_v<Shift, NoShiftSums>;
  static constexpr bool kGrads = (reads_gradients<Terms> || ...);

 public:
  /// Pairs per batch: about the pairs of one particle at h = 2 d0.
  static constexpr int kBatch = 32;

  /// `r2min[i]` receives the squared distance from particle i to the nearest
  /// particle among the pairs visited from i (for the checks); `wall` says
  /// how a fluid particle sees a boundary particle.
  RatesVisitor(const Wall& wall, const PairSide* sides, const Kind* kind, const Kernel& W, Rates& out,
               Real* r2min, const Shift& shift, const Terms&... terms)
      : wall_(wall), sides_(sides), kind_(kind), W_(W), out_(out.data()), r2min_(r2min), shift_(shift),
        terms_(terms...) {}
  /// The same with the wall's own state (`SharedWall`).
  RatesVisitor(const PairSide* sides, const Kind* kind, const Kernel& W, Rates& out, Real* r2min,
               const Shift& shift, const Terms&... terms)
    requires std::is_same_v<Wall, SharedWall>
      : RatesVisitor(SharedWall{}, sides, kind, W, out, r2min, shift, terms...) {}

  /// The particles' gradients (`GradientVisitor`), for the terms that read them.
  void set_gradients(const PairGrad* grads) noexcept { grads_ = grads; }

  /// The neighbours' gradients in a batch, where a term reads them.
  struct GradBatch {
    alignas(64) PairReal px[kBatch];
    alignas(64) PairReal py[kBatch];
    alignas(64) PairReal ux[kBatch];
    alignas(64) PairReal uy[kBatch];
    alignas(64) PairReal vx[kBatch];
    alignas(64) PairReal vy[kBatch];
  };
  struct NoGradBatch {};

  /// The pairs of a batch: the neighbour, r_ab, and the neighbour's side, one array per field.
  struct Batch {
    int n = 0;
    alignas(64) std::int32_t j[kBatch];
    alignas(64) Real rx[kBatch];
    alignas(64) Real ry[kBatch];
    alignas(64) Real r2[kBatch];
    alignas(64) PairReal u[kBatch];
    alignas(64) PairReal v[kBatch];
    alignas(64) PairReal log_rho[kBatch];
    alignas(64) PairReal rho[kBatch];
    alignas(64) PairReal inv_rho[kBatch];
    alignas(64) PairReal mass[kBatch];
    alignas(64) PairReal vol[kBatch];
    alignas(64) PairReal prr[kBatch];
    alignas(64) bool fluid[kBatch];
    [[no_unique_address]] std::conditional_t<kGrads, GradBatch, NoGradBatch> grad;
  };

  struct Acc {
    PairSide a;
    bool fluid;
    Rate sum;
    Real r2min;
    typename Shift::Acc shift;
    std::int32_t i;
    [[no_unique_address]] std::conditional_t<kGrads, PairGrad, NoGradBatch> ga;
    Batch batch;
  };

  [[nodiscard]] Acc begin(std::int32_t i) const noexcept {
    Acc acc;
    acc.a = sides_[i];
    acc.fluid = is_water(kind_[i]);
    acc.r2min = std::numeric_limits<Real>::infinity();
    acc.shift = {};
    acc.i = i;
    if constexpr (kGrads) acc.ga = grads_[i];
    return acc;
  }

  void pair(Acc& acc, std::int32_t j, Real rx, Real ry, Real r2) const noexcept {
    if (r2 == 0.) return;
    const bool b_fluid = is_water(kind_[j]);
    if constexpr (kWallPairsApart) {
      if (acc.fluid != b_fluid) {
        flush(acc);  // the pairs before this one first: the sums keep the pairs' order
        wall_pair(acc, j, b_fluid, rx, ry, r2);
        return;
      }
    }
    Batch& B = acc.batch;
    const int k = B.n;
    const PairSide& b = sides_[j];
    B.j[k] = j;
    B.rx[k] = rx;
    B.ry[k] = ry;
    B.r2[k] = r2;
    B.u[k] = b.u;
    B.v[k] = b.v;
    B.log_rho[k] = b.log_rho;
    B.rho[k] = b.rho;
    B.inv_rho[k] = b.inv_rho;
    B.mass[k] = b.mass;
    B.vol[k] = b.vol;
    B.prr[k] = b.prr;
    B.fluid[k] = b_fluid;
    if constexpr (kGrads) {
      const PairGrad& gb = grads_[j];
      B.grad.px[k] = gb.px;
      B.grad.py[k] = gb.py;
      B.grad.ux[k] = gb.ux;
      B.grad.uy[k] = gb.uy;
      B.grad.vx[k] = gb.vx;
      B.grad.vy[k] = gb.vy;
    }
    if (++B.n == kBatch) flush(acc);
  }

  void end(std::int32_t i, Acc& acc) const noexcept {
    flush(acc);
    Rate& o = out_[i];
    o.dlr += acc.sum.dlr;
    o.ax += acc.sum.ax;
    o.ay += acc.sum.ay;
    o.zeta = std::max(o.zeta, acc.sum.zeta);
    r2min_[i] = acc.r2min;
    shift_.end(i, acc.shift);
  }

 private:
  /// A pair of a fluid and a boundary particle, visited on its own: with the
  /// Riemann wall the wall takes the state the water side sees (r = x_a - x_b).
  void wall_pair(Acc& acc, std::int32_t j, bool b_fluid, Real rx, Real ry, Real r2) const noexcept {
    if constexpr (Wall::mirrors) {
      if (acc.fluid) {
        const PairSide bw = wall_.seen_by(acc.a, sides_[j], j, ry);
        visit(acc, acc.a, bw, b_fluid, j, rx, ry, r2);
      } else {
        const PairSide aw = wall_.seen_by(sides_[j], acc.a, acc.i, -ry);
        visit(acc, aw, sides_[j], b_fluid, j, rx, ry, r2);
      }
    } else {
      visit(acc, acc.a, sides_[j], b_fluid, j, rx, ry, r2);
    }
  }

  /// The pair's geometry from r_ab and the two sides' velocities.
  [[nodiscard, gnu::always_inline]] static PairGeom geometry(const Kernel& W, const PairSide& a, const PairSide& b, bool a_fluid,
                                         bool b_fluid, Real rx, Real ry, Real r2) noexcept {
    using P = PairReal;
    PairGeom g;
    g.rx = static_cast<P>(rx);
    g.ry = static_cast<P>(ry);
    g.r2 = static_cast<P>(r2);
    g.r = std::sqrt(g.r2);
    g.inv_r = P(1.) / g.r;
    g.F = W.F(g.r, g.inv_r);
    g.vdotr = (a.u - b.u) * g.rx + (a.v - b.v) * g.ry;
    g.a_fluid = a_fluid;
    g.b_fluid = b_fluid;
    return g;
  }

  /// One pair with every term, its sums added at once.
  void visit(Acc& acc, const PairSide& a, const PairSide& b, bool b_fluid, std::int32_t j, Real rx, Real ry,
             Real r2) const noexcept {
    const PairGeom g = geometry(W_, a, b, acc.fluid, b_fluid, rx, ry, r2);
    PairSum s;
    const PairGrad none{};  // a pair visited on its own holds a boundary particle: plain jumps
    std::apply([&](const auto&... t) { (call(t, a, b, none, none, g, s), ...); }, terms_);
    const Real ca = b.mass * s.q * g.F + s.f_a;
    const Real cb = a.mass * s.q * g.F + s.f_b;
    const Real z = time_step_rate(g);
    acc.sum.dlr += s.dlr_a;
    acc.sum.ax += ca * rx;
    acc.sum.ay += ca * ry;
    acc.sum.zeta = std::max(acc.sum.zeta, z);
    acc.r2min = std::min(acc.r2min, r2);
    Rate& o = out_[j];
    o.dlr += s.dlr_b;
    o.ax -= cb * rx;
    o.ay -= cb * ry;
    o.zeta = std::max(o.zeta, z);
    if constexpr (kShiftSums) shift_.pair(acc.shift, j, acc.a, sides_[j], rx, ry, r2, W_.W(g.r), g.F);
  }

  /// The batch's pairs: the terms over the arrays in one vectorised loop,
  /// then the sums of both particles in the pairs' order.
  void flush(Acc& acc) const noexcept {
    Batch& B = acc.batch;
    const int n = B.n;
    if (n == 0) return;
    B.n = 0;
    alignas(64) Real dlr_a[kBatch], dlr_b[kBatch], ca[kBatch], cb[kBatch], zeta[kBatch];
    [[maybe_unused]] alignas(64) PairReal r[kBatch], F[kBatch];
    // Locals, not members: what the loop reads unconditionally is hoisted,
    // and a branch between the kernel's shapes becomes a select.
    const PairSide a = acc.a;
    const bool a_fluid = acc.fluid;
    const Kernel W = W_;
    const auto terms = terms_;
    [[maybe_unused]] PairGrad ga{};
    if constexpr (kGrads) ga = acc.ga;
#pragma GCC ivdep
    for (int k = 0; k < n; ++k) {
      PairSide b;
      b.u = B.u[k];
      b.v = B.v[k];
      b.log_rho = B.log_rho[k];
      b.rho = B.rho[k];
      b.inv_rho = B.inv_rho[k];
      b.mass = B.mass[k];
      b.vol = B.vol[k];
      b.prr = B.prr[k];
      const PairGeom g = geometry(W, a, b, a_fluid, B.fluid[k], B.rx[k], B.ry[k], B.r2[k]);
      PairSum s;
      PairGrad gb{};
      if constexpr (kGrads) {
        gb.px = B.grad.px[k];
        gb.py = B.grad.py[k];
        gb.ux = B.grad.ux[k];
        gb.uy = B.grad.uy[k];
        gb.vx = B.grad.vx[k];
        gb.vy = B.grad.vy[k];
      }
      std::apply([&](const auto&... t) { (batch_term(t, a, b, ga, gb, g, s), ...); }, terms);
      ca[k] = b.mass * s.q * g.F + s.f_a;
      cb[k] = a.mass * s.q * g.F + s.f_b;
      dlr_a[k] = s.dlr_a;
      dlr_b[k] = s.dlr_b;
      zeta[k] = time_step_rate(g);
      if constexpr (kShiftSums) {
        r[k] = g.r;
        F[k] = g.F;
      }
    }
    // the shifting's factors of a's sums and of j's, one array per factor
    [[maybe_unused]] alignas(64) Real fa[5][kBatch], fb[5][kBatch];
    if constexpr (kShiftSums) {
      // the shifting's factors of both particles: the kernel's W, the
      // weights, then the factors
      alignas(64) Real w[kBatch];
      W.W(r, w, n);
      const ParticleShifting term = *shift_.term;
      for (int k = 0; k < n; ++k) {
        const ParticleShifting::Weights kw = term.weights(w[k], F[k]);
        const Real drho = B.rho[k] - a.rho;
        const ParticleShifting::Factors x = ParticleShifting::factors(B.vol[k], drho, kw, B.r2[k], F[k]);
        const ParticleShifting::Factors y = ParticleShifting::factors(a.vol, -drho, kw, B.r2[k], F[k]);
        fa[0][k] = x.f, fa[1][k] = x.n, fa[2][k] = x.rho, fa[3][k] = x.divr, fa[4][k] = x.c;
        fb[0][k] = y.f, fb[1][k] = y.n, fb[2][k] = y.rho, fb[3][k] = y.divr, fb[4][k] = y.c;
      }
    }
    // a's sums in locals (a store to out_ could otherwise alias them), the
    // products here, as visit() forms them (fused with the sums)
    Real dlr = acc.sum.dlr, ax = acc.sum.ax, ay = acc.sum.ay, z = acc.sum.zeta, r2min = acc.r2min;
    typename Shift::Acc shift = acc.shift;
    for (int k = 0; k < n; ++k) {
      dlr += dlr_a[k];
      ax += ca[k] * B.rx[k];
      ay += ca[k] * B.ry[k];
      z = std::max(z, zeta[k]);
      r2min = std::min(r2min, B.r2[k]);
      Rate& o = out_[B.j[k]];
      o.dlr += dlr_b[k];
      o.ax -= cb[k] * B.rx[k];
      o.ay -= cb[k] * B.ry[k];
      o.zeta = std::max(o.zeta, zeta[k]);
      if constexpr (kShiftSums) {
        shift_.pair(shift, B.j[k], {fa[0][k], fa[1][k], fa[2][k], fa[3][k], fa[4][k]},
                    {fb[0][k], fb[1][k], fb[2][k], fb[3][k], fb[4][k]}, F[k], B.rx[k], B.ry[k]);
      }
    }
    acc.sum.dlr = dlr;
    acc.sum.ax = ax;
    acc.sum.ay = ay;
    acc.sum.zeta = z;
    acc.r2min = r2min;
    acc.shift = shift;
  }

  /// A term of a batch's pair: every term but the wall-only ones, which
  /// have only pairs visited on their own to act on.
  template <class T>
  [[gnu::always_inline]] static void batch_term(const T& t, const PairSide& a, const PairSide& b, const PairGrad& ga,
                                                const PairGrad& gb, const PairGeom& g, PairSum& s) noexcept {
    if constexpr (!acts_on_wall_pairs_only<T>) call(t, a, b, ga, gb, g, s);
  }
  /// A term with the gradients where it reads them.
  template <class T>
  [[gnu::always_inline]] static void call(const T& t, const PairSide& a, const PairSide& b, const PairGrad& ga,
                                          const PairGrad& gb, const PairGeom& g, PairSum& s) noexcept {
    if constexpr (reads_gradients<T>) t(a, b, ga, gb, g, s);
    else t(a, b, g, s);
  }

  Wall wall_;
  const PairSide* sides_;
  const Kind* kind_;
  const Kernel& W_;
  Rate* out_;
  Real* r2min_;
  Shift shift_;
  std::tuple<Terms...> terms_;
  const PairGrad* grads_ = nullptr;
};

template <class Shift, class... Terms>
RatesVisitor(const PairSide*, const Kind*, const Kernel&, Rates&, Real*, const Shift&, const Terms&...)
    -> RatesVisitor<SharedWall, Shift, Terms...>;
template <class Wall, class Shift, class... Terms>
RatesVisitor(const Wall&, const PairSide*, const Kind*, const Kernel&, Rates&, Real*, const Shift&,
             const Terms&...) -> RatesVisitor<Wall, Shift, Terms...>;

}  // namespace impact::sph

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
  void pair(Acc&, std::int32_t, const PairSide&, const PairSide&, Real, Real, Real, Real, Real) const noexcept {}
  void end(std::int32_t, const Acc&) const noexcept {}
};

/// \brief The visitor of a pair loop (`CellList::for_each_pair`,
///        `PairList::for_each_pair`) that sums the terms `Terms...` of every
///        pair into `Rates` (zeroed beforehand), and with `Shift` =
///        `ParticleShifting::Sums` the shifting's sums of the same pairs.
///
/// Pairs of two boundary particles (which the solver's pair list leaves out
/// when boundary densities do not evolve) add to the boundary's density rate
/// only; coincident particles (r = 0) have no direction and are skipped.
template <class Shift, class... Terms>
class RatesVisitor {
 public:
  /// `r2min[i]` receives the squared distance from particle i to the nearest
  /// particle among the pairs visited from i (for the checks).
  RatesVisitor(const PairSide* sides, const Kind* kind, const Kernel& W, Rates& out,
               Real* r2min, const Shift& shift, const Terms&... terms)
      : sides_(sides), kind_(kind), W_(W), out_(out.data()), r2min_(r2min), shift_(shift), terms_(terms...) {}

  struct Acc {
    PairSide a;
    bool fluid;
    Rate sum;
    Real r2min;
    typename Shift::Acc shift;
  };

  [[nodiscard]] Acc begin(std::int32_t i) const noexcept {
    return {sides_[i], is_water(kind_[i]), {}, std::numeric_limits<Real>::infinity(), {}};
  }

  void pair(Acc& acc, std::int32_t j, Real rx, Real ry, Real r2) const noexcept {
    if (r2 == 0.) return;
    const bool b_fluid = is_water(kind_[j]);
    const PairSide& b = sides_[j];
    PairGeom g;
    g.rx = rx;
    g.ry = ry;
    g.r2 = r2;
    g.r = std::sqrt(r2);
    g.inv_r = 1. / g.r;
    g.F = W_.F(g.r, g.inv_r);
    g.vdotr = (acc.a.u - b.u) * rx + (acc.a.v - b.v) * ry;
    g.a_fluid = acc.fluid;
    g.b_fluid = b_fluid;
    PairSum s;
    std::apply([&](const auto&... t) { (t(acc.a, b, g, s), ...); }, terms_);
    const Real ca = b.mass * s.q * g.F + s.f_a;
    const Real cb = acc.a.mass * s.q * g.F + s.f_b;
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
    shift_.pair(acc.shift, j, acc.a, b, rx, ry, r2, g.r, g.F);
  }

  void end(std::int32_t i, const Acc& acc) const noexcept {
    Rate& o = out_[i];
    o.dlr += acc.sum.dlr;
    o.ax += acc.sum.ax;
    o.ay += acc.sum.ay;
    o.zeta = std::max(o.zeta, acc.sum.zeta);
    r2min_[i] = acc.r2min;
    shift_.end(i, acc.shift);
  }

 private:
  const PairSide* sides_;
  const Kind* kind_;
  const Kernel& W_;
  Rate* out_;
  Real* r2min_;
  Shift shift_;
  std::tuple<Terms...> terms_;
};

}  // namespace impact::sph

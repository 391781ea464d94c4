/// \file terms.hpp
/// \brief The physics terms of the SPH scheme (Pugliese Carratelli, Viccione &
///        Bovolin, TCFD 2016, section 2.1), one functor per term.
///
/// Each term sees one pair {a, b} once (the pair loop visits it from one side)
/// and adds what the pair gives to both particles into a `PairSum`: density
/// rates of a and of b, a symmetric momentum factor, and pair accelerations.
/// A scene picks its terms at compile time; a term left out is `Off` and
/// costs nothing.
#pragma once

#include <algorithm>
#include <cmath>

#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief What a term reads of one particle of the pair, in the pair pass's
///        precision: one cache line per particle in double, half of one in
///        float; refreshed from the state before each pass.
struct alignas(sizeof(PairReal) * 8) PairSide {
  PairReal u, v;      ///< velocity [m/s]
  PairReal log_rho;   ///< log of density
  PairReal rho;       ///< density [kg/m3]
  PairReal inv_rho;   ///< 1 / rho
  PairReal mass;      ///< [kg/m]
  PairReal vol;       ///< m / rho [m2]
  PairReal prr;       ///< p / rho^2

  /// The gauge pressure p = prr rho^2 [Pa].
  [[nodiscard]] PairReal p() const noexcept { return prr * rho * rho; }
};

/// \brief The geometry of the pair: r_ab = x_a - x_b, grad_a W_ab = r_ab F.
struct PairGeom {
  PairReal rx, ry;   ///< r_ab [m]
  PairReal r2, r;    ///< |r_ab|^2, |r_ab|
  PairReal inv_r;    ///< 1 / |r_ab|
  PairReal F;        ///< (dW/dr) / r
  PairReal vdotr;    ///< (v_a - v_b) . r_ab
  bool a_fluid, b_fluid;  ///< false for boundary particles
};

/// \brief What the terms add for one pair.
///
/// Density: d(log rho_a)/dt += dlr_a, d(log rho_b)/dt += dlr_b.
/// Momentum: a_a += m_b q F r_ab and a_b -= m_a q F r_ab (q symmetric in a, b:
/// momentum is conserved pair by pair), plus a_a += f_a r_ab, a_b -= f_b r_ab.
/// Accelerations of boundary particles are computed and never used.
struct PairSum {
  PairReal dlr_a = PairReal(0.), dlr_b = PairReal(0.);
  PairReal q = PairReal(0.);
  PairReal f_a = PairReal(0.), f_b = PairReal(0.);
};

/// \brief A term the scene leaves out.
struct Off {
  void operator()(const PairSide&, const PairSide&, const PairGeom&, PairSum&) const noexcept {}
};

/// \brief Continuity, eq. (2a): d(log rho_a)/dt = sum_b V_b (v_a - v_b) . grad_a W_ab.
///
/// Evolved as log(rho) with the sign that makes compression raise density
/// (the paper's M = log(1/rho) obeys dM/dt = -div v, so its eq. 2a as printed
/// carries the opposite sign).
struct Continuity {
  void operator()(const PairSide& a, const PairSide& b, const PairGeom& g, PairSum& s) const noexcept {
    s.dlr_a += b.vol * g.vdotr * g.F;
    s.dlr_b += a.vol * g.vdotr * g.F;
  }
};

/// \brief Density diffusion of Molteni & Colagrossi (2009), the second sum of
///        eq. (2a): xi h c0 sum_b V_b psi_ab . grad_a W_ab,
///        psi_ab = 2 (log rho_b - log rho_a) (x_b - x_a) / |x_b - x_a|^2,
///        so psi_ab . grad_a W_ab = -2 (log rho_b - log rho_a) F.
///
/// With `hydrostatic` the difference of a fluid at rest under gravity,
/// (log rho_b - log rho_a)_H = (g / c0^2) (y_a - y_b) to first order, is taken
/// off first (Antuono et al. 2012), so that a still layer stays still.
struct DensityDiffusion {
  PairReal k;      ///< xi h c0 [m2/s]
  PairReal hyd_k;  ///< g / c0^2 [1/m] with the hydrostatic correction, else 0

  void operator()(const PairSide& a, const PairSide& b, const PairGeom& g, PairSum& s) const noexcept {
    const PairReal dlog = (b.log_rho - a.log_rho) - hyd_k * g.ry;  // antisymmetric in a, b
    const PairReal w = -PairReal(2.) * k * dlog * g.F;
    s.dlr_a += b.vol * w;
    s.dlr_b -= a.vol * w;
  }
};

/// \brief Pressure, eq. (2b) in symmetric form:
///        dv_a/dt = -sum_b m_b (p_a / rho_a^2 + p_b / rho_b^2) grad_a W_ab.
struct PressureGradient {
  void operator()(const PairSide& a, const PairSide& b, const PairGeom&, PairSum& s) const noexcept {
    s.q -= a.prr + b.prr;
  }
};

/// \brief The paper's viscous term (Cleary's form, 2D coefficient 19.6):
///        dv_a/dt += sum_b (m_b / rho_ab) 19.6 nu (v_ab . r_ab) / (r_ab^2 + eps h^2) grad_a W_ab,
///        eps = 0.01. The paper's V_b is read as m_b / rho_ab, rho_ab the pair's
///        mean density: equal at uniform density, and symmetric in a, b.
struct Viscosity {
  PairReal k;       ///< 19.6 nu [m2/s]
  PairReal eps_h2;  ///< 0.01 h^2 [m2]

  void operator()(const PairSide& a, const PairSide& b, const PairGeom& g, PairSum& s) const noexcept {
    s.q += PairReal(2.) * k * g.vdotr / ((a.rho + b.rho) * (g.r2 + eps_h2));
  }
};

/// \brief Compression-only dissipation of the low-dissipation Riemann solver of
///        Zhang, Hu & Adams (2017, JCP 340), eq. (19)-(22), with the symmetric
///        pressure term kept:
///        dv_a/dt += -sum_b m_b beta rho_ab c0 dU / (rho_a rho_b) grad_a W_ab,
///        dU = (v_a - v_b) . e_ab > 0 only (e_ab from a to b), beta = min(eta dU / c0, 1),
///        rho_ab / (rho_a rho_b) = (1 / rho_a + 1 / rho_b) / 2.
struct RiemannDissipation {
  PairReal c0;      ///< [m/s]
  PairReal eta_c0;  ///< eta / c0 [s/m]

  void operator()(const PairSide& a, const PairSide& b, const PairGeom& g, PairSum& s) const noexcept {
    const PairReal dU = std::max(-g.vdotr * g.inv_r, PairReal(0.));
    const PairReal beta = std::min(eta_c0 * dU, PairReal(1.));
    s.q -= PairReal(0.5) * beta * c0 * dU * (a.inv_rho + b.inv_rho);
  }
};

/// \brief The continuity equation's part of the Riemann solver of Zhang, Hu &
///        Adams (2017, JCP 340), eq. (14)-(16), unlimited: the acoustic
///        solution's velocity v* carries the pressure jump
///        (p_a - p_b) / (2 rho_ab c0) along e_ab, which adds to eq. (2a)
///          d(log rho_a)/dt += sum_b V_b (p_a - p_b) |r_ab| F / (rho_ab c0),
///        rho_ab = (rho_a + rho_b) / 2: a diffusion of pressure that damps the
///        odd-even modes the symmetric pressure gradient cannot see. With
///        `rho0_g` the hydrostatic jump -rho0 g (y_a - y_b) is taken off first,
///        so that a still tank stays still.
struct RiemannContinuity {
  PairReal inv_c0;  ///< 1 / c0 [s/m]
  PairReal rho0_g;  ///< rho0 g [Pa/m] with the hydrostatic correction, else 0

  void operator()(const PairSide& a, const PairSide& b, const PairGeom& g, PairSum& s) const noexcept {
    const PairReal dp = (a.p() - b.p()) + rho0_g * g.ry;  // antisymmetric in a, b
    const PairReal w = PairReal(2.) * dp * g.r * g.F * inv_c0 / (a.rho + b.rho);
    s.dlr_a += b.vol * w;
    s.dlr_b -= a.vol * w;
  }
};

/// \brief The renormalised gradients of one particle's pressure and velocity
///        (`GradientVisitor`), which the reconstructed Riemann terms read:
///        zero where the particle has too few neighbours to form them.
struct PairGrad {
  PairReal px = PairReal(0.), py = PairReal(0.);  ///< grad p [Pa/m]
  PairReal ux = PairReal(0.), uy = PairReal(0.);  ///< grad u [1/s]
  PairReal vx = PairReal(0.), vy = PairReal(0.);  ///< grad v [1/s]
};

/// Whether a term reads the pair's gradients (`PairGrad`): it is called as
/// t(a, b, grad_a, grad_b, geometry, sum).
template <class T>
inline constexpr bool reads_gradients = requires { requires T::reads_gradients; };

/// \brief The two Riemann terms with the pair's states reconstructed to its
///        midpoint from each side's gradient (a MUSCL-type linear
///        reconstruction, unlimited; the jumps of Antuono et al.'s delta-SPH
///        diffusion): the pressure jump
///          p_L - p_R = (p_a - p_b) - (grad p_a + grad p_b) . r_ab / 2
///        and the velocity jump
///          (v_L - v_R) . r_ab = (v_a - v_b) . r_ab - r_ab . (grad v_a + grad v_b) r_ab / 2,
///        both zero in a linear field, so that a smooth flow (a wave, the
///        hydrostatic column) is not dissipated and a particle-scale mode is.
///        A pair of a fluid and a boundary particle keeps the plain jumps
///        (the continuity term's hydrostatic part removed as without the
///        reconstruction).
struct RiemannContinuityLinear {
  static constexpr bool reads_gradients = true;
  RiemannContinuity plain;

  void operator()(const PairSide& a, const PairSide& b, const PairGrad& ga, const PairGrad& gb, const PairGeom& g,
                  PairSum& s) const noexcept {
    const bool both = g.a_fluid && g.b_fluid;
    const PairReal lin = PairReal(0.5) * ((ga.px + gb.px) * g.rx + (ga.py + gb.py) * g.ry);
    const PairReal dp = (a.p() - b.p()) - (both ? lin : -plain.rho0_g * g.ry);  // antisymmetric in a, b
    const PairReal w = PairReal(2.) * dp * g.r * g.F * plain.inv_c0 / (a.rho + b.rho);
    s.dlr_a += b.vol * w;
    s.dlr_b -= a.vol * w;
  }
};

/// \brief `RiemannDissipation` on the reconstructed velocity jump
///        (`RiemannContinuityLinear`).
struct RiemannDissipationLinear {
  static constexpr bool reads_gradients = true;
  RiemannDissipation plain;

  void operator()(const PairSide& a, const PairSide& b, const PairGrad& ga, const PairGrad& gb, const PairGeom& g,
                  PairSum& s) const noexcept {
    const bool both = g.a_fluid && g.b_fluid;
    const PairReal rgr = g.rx * ((ga.ux + gb.ux) * g.rx + (ga.uy + gb.uy) * g.ry) +
                         g.ry * ((ga.vx + gb.vx) * g.rx + (ga.vy + gb.vy) * g.ry);
    const PairReal vdotr = g.vdotr - (both ? PairReal(0.5) * rgr : PairReal(0.));
    const PairReal dU = std::max(-vdotr * g.inv_r, PairReal(0.));
    const PairReal beta = std::min(plain.eta_c0 * dU, PairReal(1.));
    s.q -= PairReal(0.5) * beta * plain.c0 * dU * (a.inv_rho + b.inv_rho);
  }
};

/// \brief Lennard-Jones repulsion of Monaghan (1994), eq. (9), on a fluid
///        particle from a boundary particle closer than d0, as an acceleration:
///        f = D ((d0 / r)^p1 - (d0 / r)^p2) r_fb / r^2 (the paper prints a unit
///        vector, which is not dimensionally an acceleration).
struct LennardJones {
  /// Acts on a fluid and a boundary particle only (`RatesVisitor` visits such pairs on their own).
  static constexpr bool wall_pairs_only = true;
  PairReal D;    ///< [m2/s2]
  PairReal d0;   ///< [m]
  int p1, p2;

  /// The acceleration's factor along r_fb: f / r_fb, zero from r = d0 on.
  [[nodiscard]] PairReal factor(PairReal r2, PairReal inv_r) const noexcept {
    if (r2 >= d0 * d0) return PairReal(0.);
    const PairReal q = d0 * inv_r;
    return D * (ipow(q, p1) - ipow(q, p2)) * inv_r * inv_r;
  }

  void operator()(const PairSide&, const PairSide&, const PairGeom& g, PairSum& s) const noexcept {
    if (g.a_fluid == g.b_fluid) return;
    const PairReal f = factor(g.r2, g.inv_r);
    if (g.a_fluid) s.f_a += f;  // a_a += f r_ab, pushes a away from the wall
    else s.f_b += f;          // a_b += f r_ba = -f r_ab
  }

 private:
  static PairReal ipow(PairReal x, int e) noexcept {
    PairReal y = PairReal(1.);
    for (int k = 0; k < e; ++k) y *= x;
    return y;
  }
};

/// \brief The pair's part of the time-step limit, eq. (8):
///        zeta_a = h max_b |v_ab . x_ab| / |x_ab|^2 (this returns it without h).
[[nodiscard]] inline PairReal time_step_rate(const PairGeom& g) noexcept {
  return std::abs(g.vdotr) * g.inv_r * g.inv_r;
}

}  // namespace impact::sph

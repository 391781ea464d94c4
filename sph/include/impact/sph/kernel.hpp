/// \file kernel.hpp
/// \brief The 2D cubic spline kernel (Monaghan & Lattanzio 1985), support 2h,
///        normalisation 10 / (7 pi h^2), as SPEC section 2 states it.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Cubic spline kernel with a fixed smoothing length.
class CubicSpline {
 public:
  explicit CubicSpline(Real h) noexcept
      : h_(h), inv_h_(1. / h), sigma_(10. / (7. * std::numbers::pi * h * h)) {}

  [[nodiscard]] Real h() const noexcept { return h_; }
  [[nodiscard]] Real support() const noexcept { return 2. * h_; }

  /// W(r).
  [[nodiscard]] Real W(Real r) const noexcept {
    const Real q = r * inv_h_;
    if (q < 1.) return sigma_ * (1. - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.) {
      const Real t = 2. - q;
      return sigma_ * 0.25 * t * t * t;
    }
    return 0.;
  }

  /// dW/dr.
  [[nodiscard]] Real dW(Real r) const noexcept {
    const Real q = r * inv_h_;
    if (q < 1.) return sigma_ * inv_h_ * (-3. * q + 2.25 * q * q);
    if (q < 2.) {
      const Real t = 2. - q;
      return -0.75 * sigma_ * inv_h_ * t * t;
    }
    return 0.;
  }

  /// F(r) with 1 / r given (the pair loop has it): no division, no branch.
  [[nodiscard]] Real F(Real r, Real inv_r) const noexcept {
    const Real q = r * inv_h_;
    const Real s = sigma_ * inv_h_ * inv_h_;
    const Real t = std::max(2. - q, 0.);
    const Real inner = s * (-3. + 2.25 * q);
    const Real outer = -0.75 * s * t * t * h_ * inv_r;
    return q < 1. ? inner : outer;
  }

  /// F(r) = (dW/dr) / r, so that grad_i W_ij = (x_i - x_j) F(r_ij). Finite at r -> 0.
  [[nodiscard]] Real F(Real r) const noexcept {
    const Real q = r * inv_h_;
    const Real s = sigma_ * inv_h_ * inv_h_;
    if (q < 1.) return s * (-3. + 2.25 * q);
    if (q < 2.) {
      const Real t = 2. - q;
      return -0.75 * s * t * t / q;
    }
    return 0.;
  }

 private:
  Real h_;
  Real inv_h_;
  Real sigma_;
};

}  // namespace impact::sph

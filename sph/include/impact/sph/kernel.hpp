/// \file kernel.hpp
/// \brief The smoothing kernels, support 2h: the 2D cubic spline (Monaghan &
///        Lattanzio 1985), normalisation 10 / (7 pi h^2), as SPEC section 2
///        states it (the paper's); and the Wendland C2 kernel (Wendland 1995;
///        Dehnen & Aly 2012), normalisation 7 / (4 pi h^2), which has no
///        pairing instability.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "impact/sph/types.hpp"

namespace impact::sph {

/// The kernel's form.
enum class KernelShape : std::uint8_t {
  cubic_spline,  ///< the paper's
  wendland_c2,   ///< W = sigma (1 - q/2)^4 (2q + 1)
};

/// \brief A kernel with a fixed smoothing length.
class Kernel {
 public:
  explicit Kernel(Real h, KernelShape shape = KernelShape::cubic_spline) noexcept
      : h_(h),
        inv_h_(1. / h),
        sigma_(shape == KernelShape::wendland_c2 ? 7. / (4. * std::numbers::pi * h * h)
                                                 : 10. / (7. * std::numbers::pi * h * h)),
        shape_(shape) {}

  [[nodiscard]] Real h() const noexcept { return h_; }
  [[nodiscard]] Real support() const noexcept { return 2. * h_; }
  [[nodiscard]] KernelShape shape() const noexcept { return shape_; }

  /// W(r), zero from 2h on; written with selects, not branches, so that
  /// batches of it vectorise.
  [[nodiscard, gnu::always_inline]] Real W(Real r) const noexcept {
    const Real q = r * inv_h_;
    if (shape_ == KernelShape::wendland_c2) {
      const Real t = std::max(1. - 0.5 * q, 0.), t2 = t * t;
      return sigma_ * t2 * t2 * (2. * q + 1.);
    }
    const Real t = std::max(2. - q, 0.);
    const Real inner = sigma_ * (1. - 1.5 * q * q + 0.75 * q * q * q);
    const Real outer = sigma_ * 0.25 * t * t * t;
    return q < 1. ? inner : outer;
  }

  /// W at n distances, w[k] = W(r[k]): the shape tested once, outside the
  /// loop, so that the loop vectorises.
  template <class T>
  void W(const T* r, Real* w, int n) const noexcept {
    const Kernel K = *this;  // a local: what the loop reads is hoisted
    if (K.shape_ == KernelShape::wendland_c2) {
      for (int k = 0; k < n; ++k) w[k] = K.W(r[k]);
    } else {
      for (int k = 0; k < n; ++k) w[k] = K.W(r[k]);
    }
  }

  /// dW/dr.
  [[nodiscard]] Real dW(Real r) const noexcept {
    const Real q = r * inv_h_;
    if (shape_ == KernelShape::wendland_c2) {
      if (q >= 2.) return 0.;
      const Real t = 1. - 0.5 * q;
      return -5. * sigma_ * inv_h_ * q * t * t * t;
    }
    if (q < 1.) return sigma_ * inv_h_ * (-3. * q + 2.25 * q * q);
    if (q < 2.) {
      const Real t = 2. - q;
      return -0.75 * sigma_ * inv_h_ * t * t;
    }
    return 0.;
  }

  /// F(r) with 1 / r given (the pair loop has it): no division; in the
  /// pair pass's precision T (types.hpp, PairReal).
  template <class T>
  [[nodiscard, gnu::always_inline]] T F(T r, T inv_r) const noexcept {  // inlined: the pair batches vectorise
    const T q = r * static_cast<T>(inv_h_);
    const T s = static_cast<T>(sigma_ * inv_h_ * inv_h_);
    if (shape_ == KernelShape::wendland_c2) {
      const T t = std::max(T(1.) - T(0.5) * q, T(0.));
      return T(-5.) * s * t * t * t;
    }
    const T t = std::max(T(2.) - q, T(0.));
    const T inner = s * (T(-3.) + T(2.25) * q);
    const T outer = T(-0.75) * s * t * t * static_cast<T>(h_) * inv_r;
    return q < T(1.) ? inner : outer;
  }

  /// F(r) = (dW/dr) / r, so that grad_i W_ij = (x_i - x_j) F(r_ij). Finite at r -> 0.
  [[nodiscard]] Real F(Real r) const noexcept {
    const Real q = r * inv_h_;
    const Real s = sigma_ * inv_h_ * inv_h_;
    if (shape_ == KernelShape::wendland_c2) {
      const Real t = std::max(1. - 0.5 * q, 0.);
      return -5. * s * t * t * t;
    }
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
  KernelShape shape_;
};

}  // namespace impact::sph

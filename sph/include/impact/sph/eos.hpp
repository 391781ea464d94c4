/// \file eos.hpp
/// \brief Tait equation of state, the paper's eq. (4):
///        p = (c0^2 rho0 / gamma) ((rho / rho0)^gamma - 1).
#pragma once

#include <cmath>

#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Tait EOS with its inverse and the elastic energy it stores.
class Tait {
 public:
  Tait(Real rho0, Real c0, Real gamma) noexcept
      : rho0_(rho0),
        c0_(c0),
        gamma_(gamma),
        B_(c0 * c0 * rho0 / gamma),
        inv_rho0_(1. / rho0) {}

  [[nodiscard]] Real rho0() const noexcept { return rho0_; }
  [[nodiscard]] Real c0() const noexcept { return c0_; }
  [[nodiscard]] Real gamma() const noexcept { return gamma_; }
  /// B = c0^2 rho0 / gamma: the tension limit is -B.
  [[nodiscard]] Real B() const noexcept { return B_; }

  /// Pressure from density, eq. (4).
  [[nodiscard]] Real pressure(Real rho) const noexcept { return B_ * (power(rho * inv_rho0_, gamma_) - 1.); }
  /// Density from pressure, the inverse of eq. (4); pressures at or below the
  /// tension limit -B map to a small positive density floor.
  [[nodiscard]] Real density(Real p) const noexcept {
    const Real base = 1. + p / B_;
    return rho0_ * std::pow(base > 1e-6 ? base : 1e-6, 1. / gamma_);
  }
  /// Sound speed at density rho: c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1).
  [[nodiscard]] Real sound_speed(Real rho) const noexcept {
    return c0_ * std::pow(rho / rho0_, 0.5 * (gamma_ - 1.));
  }
  /// Specific elastic energy e(rho) = int_{rho0}^{rho} p / rho'^2 drho'
  ///   = B ((x^(gamma-1) - 1) / ((gamma - 1) rho0) + 1 / rho - 1 / rho0), x = rho / rho0.
  [[nodiscard]] Real specific_energy(Real rho) const noexcept {
    const Real g1 = gamma_ - 1.;
    return B_ * ((power(rho * inv_rho0_, g1) - 1.) / (g1 * rho0_) + 1. / rho - inv_rho0_);
  }

 private:
  /// x^e, by repeated squaring when e is a whole number up to 16 (gamma =
  /// 7: x^4 x^2 x, three multiplications deep).
  [[nodiscard]] static Real power(Real x, Real e) noexcept {
    if (e != std::round(e) || e < 0. || e > 16.) return std::pow(x, e);
    Real y = 1.;
    for (auto k = static_cast<unsigned>(e); k != 0; k >>= 1) {
      if ((k & 1U) != 0) y *= x;
      x *= x;
    }
    return y;
  }

  Real rho0_, c0_, gamma_, B_, inv_rho0_;
};

}  // namespace impact::sph

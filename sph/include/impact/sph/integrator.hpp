/// \file integrator.hpp
/// \brief The second-order predictor-corrector of Pugliese Carratelli,
///        Viccione & Bovolin (TCFD 2016), eq. (5).
#pragma once

#include <vector>

#include "impact/sph/cell_list.hpp"
#include "impact/sph/particles.hpp"
#include "impact/sph/rates.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Eq. (5), with M evolved as log(rho):
///   predict   M* = M^n + dt N^n,  v* = v^n + dt a^n,  x* = x^n + dt v^n + dt^2/2 a^n;
///   correct   M^{n+1} = M^n + dt (N^n + N*)/2,  v^{n+1} = v^n + dt (a^n + a*)/2,
///             x^{n+1} = x*.
/// Boundary particles never move; their density is integrated only when
/// `boundary_evolves` (the paper's boundary). Keeps the state at n between
/// the two calls; the caller keeps the rates at n.
class PredictorCorrector {
 public:
  PredictorCorrector(bool boundary_evolves, Periodicity periodic, int threads)
      : boundary_evolves_(boundary_evolves), periodic_(periodic), threads_(threads) {}

  /// The predicted state from the state and rates at n.
  void predict(Particles& P, const Rates& at_n, Real dt);
  /// The state at n + 1 from the saved state at n and the rates at both ends.
  void correct(Particles& P, const Rates& at_n, const Rates& at_predicted, Real dt) const;

 private:
  bool boundary_evolves_;
  Periodicity periodic_;
  int threads_;
  std::vector<Real> log_rho_, u_, v_;  // state at n
};

/// \brief The step to take toward `t_target` when the CFL step is `dt_cfl` and
///        `remaining` is left: the CFL step, the remainder when it fits (and
///        then `lands`), or half of it when less than two steps are left, so
///        that no tiny step follows a full one.
struct Landing {
  Real dt;
  bool lands;
};
[[nodiscard]] Landing landing_step(Real dt_cfl, Real remaining) noexcept;

}  // namespace impact::sph

/// \file integrator.cpp
#include "impact/sph/integrator.hpp"

#include <cstddef>

namespace impact::sph {

void PredictorCorrector::predict(Particles& P, const Rates& at_n, Real dt) {
  const std::size_t n = P.size();
  for (auto* a : {&log_rho_, &u_, &v_}) a->resize(n);
  const auto m = static_cast<std::ptrdiff_t>(n);
  const Real half_dt2 = 0.5 * dt * dt;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < m; ++i) {
    const bool fluid = P.kind[i] == Kind::fluid;
    if (!fluid && !boundary_evolves_) continue;
    log_rho_[i] = P.log_rho[i];
    P.log_rho[i] += dt * at_n[i].dlr;
    if (!fluid) continue;
    u_[i] = P.u[i];
    v_[i] = P.v[i];
    P.x[i] += dt * P.u[i] + half_dt2 * at_n[i].ax;
    P.y[i] = periodic_.wrap_once(P.y[i] + dt * P.v[i] + half_dt2 * at_n[i].ay);
    P.u[i] += dt * at_n[i].ax;
    P.v[i] += dt * at_n[i].ay;
  }
}

void PredictorCorrector::correct(Particles& P, const Rates& at_n, const Rates& at_predicted,
                                 Real dt) const {
  const auto m = static_cast<std::ptrdiff_t>(P.size());
  const Real half_dt = 0.5 * dt;
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < m; ++i) {
    const bool fluid = P.kind[i] == Kind::fluid;
    if (!fluid && !boundary_evolves_) continue;
    P.log_rho[i] = log_rho_[i] + half_dt * (at_n[i].dlr + at_predicted[i].dlr);
    if (!fluid) continue;
    P.u[i] = u_[i] + half_dt * (at_n[i].ax + at_predicted[i].ax);
    P.v[i] = v_[i] + half_dt * (at_n[i].ay + at_predicted[i].ay);
  }
}

Landing landing_step(Real dt_cfl, Real remaining) noexcept {
  if (remaining <= dt_cfl) return {remaining, true};
  if (remaining < 2. * dt_cfl) return {0.5 * remaining, false};
  return {dt_cfl, false};
}

}  // namespace impact::sph

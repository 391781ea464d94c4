/// \file term_power.cpp
/// \brief Solver::term_power: the power of each physics term on the fluid in
///        the current state, for an energy budget (where the energy goes).
///
/// The rates are linear in the terms (a pair's sum is the sum of what each
/// term adds), so one pass per term, with that term alone, splits the rates
/// of the solver's pass exactly; the power of a term is what its rates do to
/// the fluid's energy, mechanical sum m v . a plus elastic sum m (p / rho)
/// d(log rho)/dt. In a symmetric scheme continuity and pressure exchange
/// kinetic and elastic energy and their powers cancel pair by pair, up to the
/// wall's share and a second-order term of the V_b form of eq. (2a):
/// m_a m_b F (v_ab . r_ab) (1/rho_b - 1/rho_a) (p_a/rho_a - p_b/rho_b) per pair.
#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>

#include "impact/sph/solver.hpp"

namespace impact::sph {

const std::vector<TermPower>& Solver::term_power(const std::uint8_t* region) {
  const std::size_t n = P_.size();
  const auto ni = static_cast<std::ptrdiff_t>(n);
  term_powers_.clear();
  term_r2min_.resize(n);

  // sum_i f(i) over the fluid, by region (all in region 0 without `region`).
  auto by_region = [&](const auto& f) {
    Real sum[TermPower::kRegions] = {};
#pragma omp parallel for schedule(static) reduction(+ : sum[:TermPower::kRegions]) num_threads(threads_)
    for (std::ptrdiff_t i = 0; i < ni; ++i)
      if (P_.kind[i] == Kind::fluid) sum[region ? std::min<int>(region[i], TermPower::kRegions - 1) : 0] += f(i);
    std::array<Real, TermPower::kRegions> out{};
    std::copy(std::begin(sum), std::end(sum), out.begin());
    return out;
  };
  auto power = [&](const char* name, const std::array<Real, TermPower::kRegions>& split) {
    TermPower t{name, 0., {}};
    for (const Real w : split) t.watts_per_m += w;
    if (region) t.by_region = split;
    return t;
  };

  // One pass with `term` alone (the pair list and pair sides of the current
  // state, as the solver's own pass sees them), then its power on the fluid.
  auto power_of = [&](const auto& term) {
    term_rates_.assign(n, Rate{});
    auto pass = [&](const auto& wall) {
      RatesVisitor v(wall, sides_.data(), P_.kind.data(), W_, term_rates_, term_r2min_.data(), NoShiftSums{},
                     term);
      v.set_gradients(grads_.data());
      pairs_list_.for_each_pair(P_.x.data(), P_.y.data(), threads_, v);
    };
    if (scene_.sph.boundary == scene::Boundary::riemann) {  // the wall's state per pair, as the solver's pass
      MirrorWall wall = mirror_wall_;
      wall.nx = P_.nx.data();
      wall.ny = P_.ny.data();
      pass(wall);
    } else {
      pass(SharedWall{});
    }
    return by_region([&](std::ptrdiff_t i) {
      const Rate& r = term_rates_[static_cast<std::size_t>(i)];
      const Real rho = P_.rho[i];
      // the EOS pressure: the derivative of the elastic energy energy() counts
      return P_.mass[i] * (P_.u[i] * r.ax + P_.v[i] * r.ay + eos_.pressure(rho) / rho * r.dlr);
    });
  };
  auto add = [&](const char* name, bool on, const auto& term) {
    if (on) term_powers_.push_back(power(name, power_of(term)));
  };

  // The terms of the solver's pass, switched on as the constructor's mask
  // switches them: one line per term.
  const bool rec = scene_.sph.riemann_reconstruction;
  if (rec) gradients();  // of the current state, as the solver's pass reads them
  add("continuity", true, Continuity{});
  add("pressure", true, PressureGradient{});
  add("density diffusion", scene_.physics.density_diffusion, diffusion_);
  if (rec) add("Riemann continuity", scene_.sph.riemann_continuity, RiemannContinuityLinear{riemann_continuity_});
  else add("Riemann continuity", scene_.sph.riemann_continuity, riemann_continuity_);
  add("viscosity", scene_.physics.viscosity, viscosity_);
  if (rec) add("Riemann dissipation", scene_.sph.front == scene::Front::riemann, RiemannDissipationLinear{riemann_});
  else add("Riemann dissipation", scene_.sph.front == scene::Front::riemann, riemann_);
  add("Lennard-Jones", scene_.physics.lennard_jones, lennard_jones_);

  if (g_ != 0.) {  // rates() adds -g to the fluid's ay
    auto mv = by_region([&](std::ptrdiff_t i) { return P_.mass[i] * P_.v[i]; });
    for (Real& x : mv) x *= -g_;
    term_powers_.push_back(power("gravity", mv));
  }
  return term_powers_;
}

}  // namespace impact::sph

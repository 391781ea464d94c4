/// \file solver.hpp
/// \brief The weakly compressible SPH scheme of Pugliese Carratelli, Viccione &
///        Bovolin (TCFD 2016), section 2.1: log-density continuity with the
///        Molteni-Colagrossi diffusion (eq. 2a, sign fixed by physics), the
///        symmetric pressure term and the paper's viscous term (eq. 2b), Tait
///        EOS (eq. 4), Lennard-Jones wall repulsion (eq. 9), the
///        predictor-corrector of eq. (5) and the time step of eq. (7)-(8).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "impact/scene/scene.hpp"
#include "impact/sph/cell_list.hpp"
#include "impact/sph/eos.hpp"
#include "impact/sph/kernel.hpp"
#include "impact/sph/particles.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Everything the solver needs, independent of the scene's geometry.
struct SolverConfig {
  Real d0 = 0.005;
  Real h = 0.0065;
  Real rho0 = 1000.;
  Real c0 = 1400.;
  Real gamma = 7.;
  Real nu = 1e-6;
  Real g = 9.81;
  Real xi = 0.1;
  bool diffusion_hydrostatic = false;  ///< subtract the hydrostatic density difference in psi_ij
  Real cfl = 0.25;
  bool gravity = false;
  bool viscosity = false;
  bool density_diffusion = false;
  bool lennard_jones = false;
  Real lj_D = 0.;
  int lj_p1 = 12;
  int lj_p2 = 6;
  scene::Boundary boundary = scene::Boundary::adami;
  scene::Front front = scene::Front::none;
  Real riemann_eta = 3.;
  Periodicity periodic;
  int threads = 0;
  int reorder_every = 20;  ///< steps between physical reorders of the arrays by cell

  [[nodiscard]] static SolverConfig from(const scene::Scene& s);
};

/// \brief Field maximum of the fluid pressure and where it sits.
struct FieldPeak {
  Real p = 0., x = 0., y = 0.;
};

/// \brief Energy of the fluid per unit width [J/m].
struct Energy {
  Real kinetic = 0., potential = 0., elastic = 0.;
  [[nodiscard]] Real total() const noexcept { return kinetic + potential + elastic; }
};

/// \brief Shepard-normalised kernel interpolation of fluid pressure at a point.
struct ProbeReading {
  Real p = 0.;           ///< sum W V p / sum W V (NaN when the kernel sum is zero)
  Real kernel_sum = 0.;  ///< sum W V over fluid particles
};

/// \brief The SPH solver: owns the particles, advances them one
///        predictor-corrector step at a time.
class Solver {
 public:
  Solver(SolverConfig cfg, Particles particles);

  /// \brief One step of eq. (5), never past `t_target`: the step is the CFL
  ///        step of eq. (7)-(8), shortened to land on t_target exactly.
  /// \return the step taken.
  Real step(Real t_target);

  [[nodiscard]] Real time() const noexcept { return t_; }
  [[nodiscard]] long steps() const noexcept { return steps_; }
  [[nodiscard]] Real last_dt() const noexcept { return dt_; }
  [[nodiscard]] const Particles& particles() const noexcept { return P_; }
  [[nodiscard]] const SolverConfig& config() const noexcept { return cfg_; }
  [[nodiscard]] const CubicSpline& kernel() const noexcept { return W_; }
  [[nodiscard]] const Tait& eos() const noexcept { return eos_; }
  /// Pair interactions evaluated so far (both sides of each pair count).
  [[nodiscard]] std::uint64_t pair_count() const noexcept { return pairs_; }

  [[nodiscard]] ProbeReading probe(Real px, Real py) const;
  [[nodiscard]] FieldPeak field_peak() const;
  [[nodiscard]] Energy energy() const;
  [[nodiscard]] Vec2 momentum() const;
  /// True when every fluid particle's state is finite.
  [[nodiscard]] bool finite() const;

  /// \brief Rates of the current state (for tests): d(log rho)/dt, acceleration.
  void compute_rates_now();
  [[nodiscard]] const std::vector<Real>& rate_log_rho() const noexcept { return dlr_; }
  [[nodiscard]] const std::vector<Real>& rate_ax() const noexcept { return ax_; }
  [[nodiscard]] const std::vector<Real>& rate_ay() const noexcept { return ay_; }

 private:
  using RatesFn = void (Solver::*)();

  void refresh_state();   // p, rho, V, p/rho^2 from log rho; boundary pressures (Adami)
  void adami_boundary();  // Adami, Hu & Adams (2012), eq. (27)-(28), free-slip velocity
  void reorder();
  Real rates();           // N, a, zeta for the current state; returns the eq. (7) step
  template <bool Visc, bool Diff, bool LJ, bool Riem>
  void rates_impl();
  template <int Mask>
  void rates_masked() {
    rates_impl<(Mask & 1) != 0, (Mask & 2) != 0, (Mask & 4) != 0, (Mask & 8) != 0>();
  }
  template <std::size_t... I>
  static constexpr std::array<RatesFn, sizeof...(I)> make_table(std::index_sequence<I...>) {
    return {&Solver::rates_masked<static_cast<int>(I)>...};
  }

  SolverConfig cfg_;
  Particles P_;
  CubicSpline W_;
  Tait eos_;
  CellList cells_;
  RatesFn rates_fn_ = nullptr;

  Real t_ = 0.;
  Real dt_ = 0.;
  long steps_ = 0;
  std::uint64_t pairs_ = 0;

  std::vector<std::uint8_t> evolves_;  // 1 for particles whose density is integrated
  // Per-particle derived quantities.
  std::vector<Real> vol_, prr_;        // m / rho, p / rho^2
  // Rates and the eq. (7)-(8) denominators.
  std::vector<Real> dlr_, ax_, ay_, zeta_;
  // State and rates at step n for the predictor-corrector.
  std::vector<Real> x0_, y0_, u0_, v0_, lr0_, dlr0_, ax0_, ay0_;
  // Scratch for reordering.
  std::vector<Real> scratch_;
  std::vector<std::uint8_t> scratch8_;
  std::vector<std::uint32_t> scratch32_;
  std::vector<Kind> scratchK_;
};

}  // namespace impact::sph

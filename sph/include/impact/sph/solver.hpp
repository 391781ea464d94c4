/// \file solver.hpp
/// \brief The weakly compressible SPH solver of Pugliese Carratelli, Viccione &
///        Bovolin (TCFD 2016), section 2.1: it owns the particles and advances
///        them one predictor-corrector step (eq. 5) at a time, with the terms
///        of terms.hpp that the scene's [physics] table asks for, the step of
///        eq. (7)-(8), and the wall of the scene's [sph] boundary; with
///        [physics] pressure_floor no pressure (EOS or wall) falls below
///        p_vapour - p_atm, with [physics] shifting the particles are
///        shifted after each step (shifting.hpp), and with [physics] inflow
///        the inflow buffer (inflow.hpp) feeds the fluid at x = 0.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "impact/scene/scene.hpp"
#include "impact/sph/adami_wall.hpp"
#include "impact/sph/cell_list.hpp"
#include "impact/sph/eos.hpp"
#include "impact/sph/gradients.hpp"
#include "impact/sph/inflow.hpp"
#include "impact/sph/integrator.hpp"
#include "impact/sph/kernel.hpp"
#include "impact/sph/pair_list.hpp"
#include "impact/sph/particles.hpp"
#include "impact/sph/rates.hpp"
#include "impact/sph/shifting.hpp"
#include "impact/sph/terms.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Choices of a solver that are not scene keys.
struct SolverOptions {
  Periodicity periodic;    ///< periodic in y (tests of a layer without ends)
  /// The cell and pair lists are rebuilt (and the arrays reordered by cell)
  /// whenever the next predictor would take a particle more than half the
  /// skin from where it was at the last build; and, when this is > 0, at
  /// least every this many steps.
  int reorder_every = 0;
  Real skin_over_h = 0.2;  ///< pair-list skin [h]: 0.2 h is about 60 steps at 10 m/s, c0 = 1400
  /// OpenMP threads where the scene's [sph] threads is 0; 0 here too: the
  /// runtime's default (`run` passes the cores free when the run starts).
  int threads = 0;
};

/// \brief The power of one physics term on the fluid (Solver::term_power).
struct TermPower {
  static constexpr int kRegions = 4;  ///< at most this many regions of the fluid
  const char* name;   ///< the term, e.g. "pressure"
  Real watts_per_m;   ///< [W/m]
  std::array<Real, kRegions> by_region{};  ///< the same over each region's particles, where asked for [W/m]
};

/// \brief The SPH solver.
class Solver {
 public:
  /// The scene gives the fluid, the terms ([physics]) and the numerics ([sph]).
  Solver(const scene::Scene& s, Particles particles, SolverOptions opt = {});

  /// \brief One step of eq. (5), never past `t_target`: the CFL step of
  ///        eq. (7)-(8), shortened to land on t_target exactly.
  /// \return the step taken.
  Real step(Real t_target);

  [[nodiscard]] Real time() const noexcept { return t_; }
  [[nodiscard]] long steps() const noexcept { return steps_; }
  [[nodiscard]] Real last_dt() const noexcept { return dt_; }
  [[nodiscard]] const Particles& particles() const noexcept { return P_; }
  [[nodiscard]] const scene::Scene& scene() const noexcept { return scene_; }
  /// The cell list (for probes): cells of 2h + skin, valid for queries of
  /// radius 2h about fixed points while the pair list is.
  [[nodiscard]] const CellList& cells() const noexcept { return cells_; }
  [[nodiscard]] const Kernel& kernel() const noexcept { return W_; }
  [[nodiscard]] const Tait& eos() const noexcept { return eos_; }
  /// Gravity along -y as the scene has it (0 when [physics] gravity is off).
  [[nodiscard]] Real gravity() const noexcept { return g_; }
  /// OpenMP threads the solver runs on.
  [[nodiscard]] int threads() const noexcept { return threads_; }
  /// Particle pairs visited so far (each pair once per rate evaluation).
  [[nodiscard]] std::uint64_t pair_count() const noexcept { return pairs_; }
  /// Fluid particles removed so far for leaving the domain box ([checks] escape = "remove").
  [[nodiscard]] long removed() const noexcept { return removed_; }
  /// Kinetic, potential and elastic energy the removed particles took with them [J/m].
  [[nodiscard]] Real removed_energy() const noexcept { return removed_energy_; }
  /// What the inflow ([physics] inflow) has brought in so far.
  [[nodiscard]] const InflowTally& inflow() const noexcept { return inflow_.tally(); }

  /// Distance of the nearest pair with a fluid particle in it at the last
  /// rate evaluation [m] (infinity when there is none).
  [[nodiscard]] Real nearest_pair() const;

  /// \brief Rates of the current state (for tests).
  const Rates& compute_rates_now();

  /// \brief One rate evaluation on the pair list as it stands (no rebuild,
  ///        no state refresh): the pass each half step runs, the predictor's
  ///        (`with_shift_sums` false) or the corrector's, which also sums the
  ///        shifting where the scene shifts. For benchmarks; returns the
  ///        pairs visited.
  std::uint64_t rate_pass(bool with_shift_sums);
  /// Entries of the pair list (pairs within the radius plus its skin).
  [[nodiscard]] std::size_t pair_list_entries() const noexcept { return pairs_list_.size(); }

  /// \brief The power of each term the scene has on, in the current state,
  ///        for an energy budget: per term, one pair pass with that term
  ///        alone, then sum over the fluid of m (u ax + v ay) + m (p / rho)
  ///        d(log rho)/dt (mechanical plus elastic, de/dt = (p / rho^2)
  ///        drho/dt with the EOS pressure, as energy() counts it); the last
  ///        entry, with gravity on, is gravity's, -g sum m v = -dE_pot/dt.
  ///        The sum of all is d(E_kin + E_elastic)/dt of the rates; without
  ///        gravity's, d(E_kin + E_pot + E_elastic)/dt. No allocation after
  ///        the first call; step() never calls it. The view is valid
  ///        until the next call.
  ///        With `region` (one entry per particle, below
  ///        TermPower::kRegions, for the fluid's), each power is also split
  ///        by region.
  const std::vector<TermPower>& term_power(const std::uint8_t* region = nullptr);

 private:
  using PairPass = std::uint64_t (Solver::*)(Rates&);

  void refresh_state();  // rho, p (eq. 4), 1/rho, V, p/rho^2 from log rho; the wall (Adami)
  void refresh_particle(std::ptrdiff_t i);  // the same for one particle
  void refresh_wall();    // the wall's state (Adami) and pair sides
  void set_side(std::ptrdiff_t i);          // particle i's pair side from its state
  void rebuild();         // cell list, arrays in cell order, pair list
  void remove_escaped();  // [checks] escape = "remove"
  void check() const;     // the [checks] of the state; throws Blowup
  void shift(Real dt);    // [physics] shifting: move the fluid particles after a step (sums of the corrector's pass)
  [[noreturn]] void fail(std::size_t i, const std::string& what) const;
  [[nodiscard]] bool stale_after(Real dt) const;  // would the predictor take a particle past the skin?
  // the rates of the current state; returns the eq. (7) step, or for the
  // corrector's pass, which needs none, infinity; the corrector's pass also
  // forms the shifting's sums where every particle is shifted
  Real rates(Rates& out, bool corrector = false);
  template <int Mask>
  std::uint64_t pair_pass(Rates& out);
  template <std::size_t... I>
  static constexpr std::array<PairPass, sizeof...(I)> pass_table(std::index_sequence<I...>) {
    return {pass_entry<I>()...};
  }
  template <std::size_t I>
  static constexpr PairPass pass_entry();  // the pass of mask I, or none for a mask no scene selects
  void gradients();  // grads_ of the current state ([sph] riemann_reconstruction)
  static constexpr Real kGradMinDet = 0.05;  // det M below which a particle's gradients are zero
  [[nodiscard]] bool evolves(Kind k) const noexcept { return k == Kind::fluid || boundary_evolves_; }

  scene::Scene scene_;
  SolverOptions opt_;
  int threads_;
  Real g_;
  bool boundary_evolves_;  // the paper's boundary: densities integrated like the fluid's
  Particles P_;
  Particles scratch_;
  Kernel W_;
  Tait eos_;
  CellList cells_;
  PairList pairs_list_;
  AdamiWall wall_;  // the Adami wall's particles and their fluid neighbours
  PredictorCorrector integrator_;
  InflowBuffer inflow_;  // [physics] inflow
  Rates rates_;      // at step n
  Rates predicted_;  // at the predicted state
  Rates term_rates_;               // term_power(): one term's rates
  std::vector<Real> term_r2min_;   // term_power(): the pass's nearest pairs (r2min_ left as it was)
  std::vector<TermPower> term_powers_;
  PairPass pass_ = nullptr;
  PairPass pass_shift_ = nullptr;  // the same terms and the shifting's sums

  // The terms with the scene's constants.
  DensityDiffusion diffusion_{};
  Viscosity viscosity_{};
  RiemannDissipation riemann_{};
  RiemannContinuity riemann_continuity_{};
  MirrorWall mirror_wall_{};
  LennardJones lennard_jones_{};
  ParticleShifting shifting_{};
  Real p_floor_;  // [physics] pressure_floor (gauge), -inf without it

  Real t_ = 0.;
  Real dt_ = 0.;
  long steps_ = 0;
  std::uint64_t pairs_ = 0;
  long last_rebuild_ = 0;
  long removed_ = 0;
  Real removed_energy_ = 0.;
  Real dt_floor_ = 0.;  // [checks] dt_min times the initial estimate

  std::vector<PairSide> sides_;  // what the pair terms read, per particle
  std::vector<std::uint8_t> fluid_;  // 1 for fluid particles (pair-list filter)
  std::vector<Real> r2min_;          // squared distance to the nearest listed neighbour (checks)
  std::vector<ShiftSum> shift_sums_;  // [physics] shifting
  std::vector<GradSum> grad_sums_;    // [sph] riemann_reconstruction: the gradients' sums
  std::vector<PairGrad> grads_;       // and the gradients
  bool shift_all_ = false;  // [sph] shifting_scope = "all": the sums ride on the corrector's pass
  std::vector<std::uint8_t> near_surface_;  // shifting_scope all: near a free surface (NearSurface)
};

}  // namespace impact::sph

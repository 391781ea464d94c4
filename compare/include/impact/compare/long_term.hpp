/// \file long_term.hpp
/// \brief The long term (ST to 2 s, inflow against the wall): the jet or the
///        reflected bore of each solver's run against shallow-water theory,
///        and the SPH energy budget.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "impact/compare/record.hpp"
#include "impact/scene/scene.hpp"

namespace impact::compare {

/// \brief One solver's long-term outcome (long_term.csv).
struct LongTermRow {
  std::string solver;  ///< sph or foam
  double fr = 0.;
  std::string regime;  ///< "jet" (Fr > 1) or "reflected bore"
  std::optional<double> runup_m, runup_t_s;  ///< the largest wall run-up and when
  /// The reflected bore at the gauge nearest the wall ([probes] gauges[0]):
  /// the mean depth behind it, and its speed between the first two gauges.
  std::optional<double> h1_m, bore_speed_mps;
  std::optional<double> h1_far_m;  ///< the same depth at the second gauge
  double h1_theory_m = 0., bore_speed_theory_mps = 0.;
  /// The wall force at the end (mean over its last 0.1 s) and rho0 g h1^2 / 2 of the theory's h1.
  std::optional<double> wall_force_npm;
  double ref_force_npm = 0.;
  std::optional<double> ct_s;
  std::string status;
  /// The jet only: how fast the run-up climbs over 1/8 to 5/8 of h0 / v0 after
  /// the impact (least squares), against the pressure impulse's surface speed
  /// at the first column of particles or cells (half a d0 or a cell from the wall).
  std::optional<double> sheet_speed_mps;
  double sheet_speed_theory_mps = 0., first_column_m = 0.;
};

/// \brief The SPH energy budget per width [J/m]: E = kinetic + potential +
///        elastic of the fluid; `dissipated` = E(0) + inflow - removed - E.
struct EnergyBudget {
  std::vector<double> t, kinetic, potential, elastic, inflow, removed, dissipated;
  /// Dissipated per second of ST over the run [W/m], and as a fraction of
  /// E(0) + inflow at the end.
  double loss_rate = 0., loss_fraction = 0.;
  /// The hydraulic jump's own dissipation over the run [W/m] (reflected bore
  /// only; 0 otherwise): rho0 g h0 (v0 + w) (h1 - h0)^3 / (4 h0 h1).
  double jump_rate = 0.;
};

/// Limits the status of a reflected bore is judged by (relative to theory).
inline constexpr double kBoreHeightTol = 0.03, kBoreSpeedTol = 0.05, kBoreForceTol = 0.03;

/// \brief The row of one run of a long-term scene.
[[nodiscard]] LongTermRow long_term_row(const scene::Scene& s, const Record& r);

/// \brief The energy budget of a run that records one (SPH); nullopt otherwise.
[[nodiscard]] std::optional<EnergyBudget> energy_budget(const scene::Scene& s, const Record& r);

}  // namespace impact::compare

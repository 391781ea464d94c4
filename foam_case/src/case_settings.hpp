/// \file case_settings.hpp
/// \brief The OpenFOAM case's `caseSettings` dictionary, written from a Scene:
///        every number of the Eulerian case in one place, used as `$var` by
///        blockMeshDict, the fields, thermophysical properties and controlDict.
#pragma once

#include <string>
#include <vector>

#include "impact/scene/scene.hpp"

namespace impact::foam {

/// Options that change the case without changing the scene.
struct SettingsOptions {
  double end_time = 0.;  ///< simulated time [s]; 0 = the scene's run.end_time
  double dt = 0.;        ///< fixed time step [s]; 0 = Scene::foam_dt()
};

/// Reference temperature of both phases [K].
inline constexpr double kTemperature = 300.;
/// Lowest absolute pressure the solver allows (pMin) without [physics]
/// pressure_floor [Pa]: the gas law needs p > 0; with the floor, pMin is
/// [fluid] p_vapour.
inline constexpr double kPMin = 1e3;

/// The air phase of the incompressible (interFoam) case.
inline constexpr double kAirRho = 1.2;       ///< [kg/m3]
inline constexpr double kAirNu = 1.48e-5;    ///< [m2/s]
inline constexpr double kSigma = 0.07;       ///< surface tension of water and air [N/m]
/// Incompressible case: above the fine region (square cells of [foam] cell up
/// to h0 + max(h0, v0^2 / 2g), the still water plus the velocity head the
/// bulk of a jet climbs), the rows grow geometrically, by at most kMaxGrowth
/// from one row to the next, to at most kMaxStretch cells tall at the top of
/// the domain.
inline constexpr double kMaxStretch = 10.;
inline constexpr double kMaxGrowth = 1.1;

/// \brief Numbers derived from a scene for the case; checked on construction.
struct CaseNumbers {
  bool incompressible = false;  ///< interFoam ([physics] compressible = false), else compressibleInterFoam
  double dx = 0.;          ///< square cell size [m]
  int nx = 0, ny = 0;      ///< cells along x (0..L) and y (0..height)
  int ny_water = 0;        ///< rows of cells below h0
  int ny_fine = 0;         ///< rows of square cells above h0 (all of the air rows without grading)
  int ny_graded = 0;       ///< rows above the fine region, growing geometrically (0: none)
  double y_fine = 0.;      ///< top of the square cells [m]
  double grading = 1.;     ///< last over first cell height of the graded rows
  std::vector<double> y_edges;  ///< y of the cell edges of a column, 0 to y_top (ny + 1 values) [m]
  double y_top = 0.;       ///< top of the domain [m]
  double z_mid = 0.;       ///< mid-thickness of the one-cell-thick slab [m]
  double dt = 0.;          ///< fixed time step; interFoam: the first (adaptive) step [s]
  long n_steps = 0;        ///< time steps to the end (compressible); samples to the end (incompressible)
  double end_time = 0.;    ///< n_steps * dt (compressible); a whole number of sample intervals [s]
  double sample_interval = 0.;  ///< incompressible: run time between the samples ([probes] interval) [s]
  std::vector<double> gauge_x;  ///< incompressible: the x of the cell centre each gauge reads [m]
  double water_R = 0.;     ///< perfectFluid R = c0^2 / T [J/kg/K]
  double p_amb = 0.;       ///< ambient pressure [fluid] p_atm [Pa]
  double p_min = 0.;       ///< lowest absolute pressure (pMin) [Pa]
  double water_rho0 = 0.;  ///< perfectFluid rho0, so that rho(p_atm) = scene rho0 [kg/m3]
  long probe_every = 1;    ///< probes write every this many steps
  long field_every = 1;    ///< p and alpha.water are written every this many steps
  std::vector<double> snapshots;   ///< snapshot times that fall within the run [s]
  std::vector<long> snapshot_steps;  ///< the time step (compressible) or sample (incompressible) nearest each snapshot
};

/// \brief Derive and check the case numbers. Throws scene::SceneError naming
///        the scene key when the scene cannot be meshed as asked (L, h0 and
///        the square-celled part of height - h0 must be whole multiples of
///        [foam] cell) or asks for what the case does not model (an inflow in
///        the compressible case, an incompressible case without one).
[[nodiscard]] CaseNumbers case_numbers(const scene::Scene& s, const SettingsOptions& opt = {});

/// \brief The text of the caseSettings dictionary for a scene.
[[nodiscard]] std::string case_settings(const scene::Scene& s, const SettingsOptions& opt = {});

}  // namespace impact::foam

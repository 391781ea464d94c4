/// \file check.hpp
/// \brief Regression mode: the tables of a results folder against a
///        tolerance file (TOML) that states, row by row, how far each solver
///        may sit from the references and from the other solver.
#pragma once

#include "impact/compare/csv.hpp"
#include "impact/compare/results.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace impact::compare {

/// One comparison made by `check`.
struct CheckResult {
  std::string what;   ///< which row and quantity, in words
  double value = 0.;  ///< the measured quantity
  double limit = 0.;  ///< its tolerance
  bool pass = false;
};

/// \brief Compare the tables of each results folder against the tolerance
///        file. Tolerance keys (all optional):
///        [very_short] sph, foam (|rel_err|), sph-foam (|p_sph - p_foam| / p_J at
///        the same c0 and ST), st (the STs to check; default all) on
///        very_short.csv; [wall_agreement.<window>] <pair> = { rms, peak } on
///        wall_agreement.csv; [short_term] impulse (wall_impulse.csv), runup
///        (runup.csv, both definitions), mean (short_term.csv), SPH against
///        OpenFOAM relative to OpenFOAM's, and mass (series_foam.csv,
///        OpenFOAM's relative change); [long_term] h1, speed, force, runup
///        (long_term.csv; a dam break's folder is judged on none of them).
///        A key with no row to check fails (missing data never passes).
///        Throws ReadError for a malformed tolerance file or table.
[[nodiscard]] std::vector<CheckResult> check(const std::filesystem::path& tolerances,
                                             const std::vector<std::filesystem::path>& dirs);

/// The same on folders already read (summary's targets).
[[nodiscard]] std::vector<CheckResult> check_results(const std::filesystem::path& tolerances,
                                                     const std::vector<Results>& folders);

}  // namespace impact::compare

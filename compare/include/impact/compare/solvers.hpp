/// \file solvers.hpp
/// \brief The sources of a row in the tables, by the id the CSV files use
///        (`solver` column), with the names the reports and figures show.
#pragma once

#include <string>

namespace impact::compare {

/// \brief One source of results.
struct SolverLabel {
  const char* id;      ///< CSV id: sph, foam, paper-sph, paper-flow3d, analytic, acoustic
  const char* name;    ///< the method: "SPH", "OpenFOAM", "Flow3D", ...
  const char* origin;  ///< "this suite", "paper" or "analytic"
};

/// \brief The label of a solver id; an unknown id names itself.
[[nodiscard]] SolverLabel solver_label(const std::string& id);

/// "SPH (this suite)", "Flow3D (paper)", "acoustic series (analytic)".
[[nodiscard]] std::string long_name(const std::string& id);
/// "SPH", "paper Flow3D": the name, with "paper" before the paper's.
[[nodiscard]] std::string short_name(const std::string& id);

}  // namespace impact::compare

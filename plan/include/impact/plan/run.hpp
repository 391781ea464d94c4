/// \file run.hpp
/// \brief One run of a solver: a scene, a solver and overrides; what it
///        depends on (its stamp), where it writes, and its command line.
///        `./Allrun` (through `conduct`) and the study plan their runs as
///        these and run them through one runner (runner.hpp).
#pragma once

#include "impact/plan/runner.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace impact::plan {

enum class Solver { sph, foam };

[[nodiscard]] const char* to_string(Solver s) noexcept;

/// \brief A run: the solver's own command on a scene file with overrides.
struct RunSpec {
  Solver solver = Solver::sph;
  std::filesystem::path scene;    ///< the scene file
  std::vector<std::string> sets;  ///< "table.key=value" overrides, in order
  /// The run's folder: its `stamp` file (and whatever its caller keeps there).
  std::filesystem::path dir;
  /// What the solver writes: the SPH run file (`<name>.h5`), or the OpenFOAM
  /// case folder, which the case's Allrun makes anew.
  std::filesystem::path output;
};

/// What a run depends on: the solver, the scene file's text and the
/// overrides; 16 hex digits (64-bit FNV-1a: the same on every machine and
/// build). Throws std::runtime_error when the scene file cannot be read.
[[nodiscard]] std::string stamp(const RunSpec& r);

/// Whether `r.dir` holds a complete run made with this stamp: the stamp file
/// matches, and the SPH run file says complete = 1 or the case has COMPLETE.
[[nodiscard]] bool up_to_date(const RunSpec& r, const std::string& stamp);

/// Records the stamp once the run finished (`r.dir/stamp`).
void write_stamp(const RunSpec& r, const std::string& stamp);

/// Forgets a previous run's stamp, before the run is made again.
void clear_stamp(const RunSpec& r);

/// The programs a run calls.
struct Tools {
  std::filesystem::path sph;          ///< build/sph/sph
  std::filesystem::path foam_allrun;  ///< foam_case/Allrun
  int np = 1;                         ///< MPI ranks of an OpenFOAM run
};

/// The solver's command line for the run.
[[nodiscard]] std::vector<std::string> command(const RunSpec& r, const Tools& t);

/// `how` with what the run asks of it: an OpenFOAM run its MPI ranks as
/// tasks of one core each, an SPH run one task with this machine's cores.
[[nodiscard]] Launcher resources(const RunSpec& r, const Tools& t, Launcher how);

}  // namespace impact::plan

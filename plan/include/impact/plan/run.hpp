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
  /// An SPH run's threads (`sph run --threads`; 0: the scene's). Not part of
  /// the stamp: the results do not depend on them.
  int threads = 0;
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

/// \brief How a scene's runs share the machine's cores.
///
/// The OpenFOAM case takes `np_asked` ranks (> 0), else every core from
/// kCellsForEveryCore cells on and one rank below (measured on 2 cores: the
/// paper scene's 32,000 cells ran 92 s serial, 56 s on 2 ranks; the quick
/// paper scene's 5,120 cells 14 s serial, 22 s on 2 ranks). Where the case
/// leaves cores free, the SPH runs go beside the OpenFOAM runs on those
/// (each solver's runs in turn); else the SPH runs first, on the scene's
/// threads, then the OpenFOAM runs.
struct Schedule {
  int np = 1;                 ///< the OpenFOAM case's ranks
  int sph_threads = 0;        ///< the SPH's threads beside the case; 0: the scene's
  bool side_by_side = false;  ///< the two solvers' runs at once
};
inline constexpr double kCellsForEveryCore = 20000.;
[[nodiscard]] Schedule schedule(double foam_cells, int np_asked, bool sph_only, int cores);

/// The solver's command line for the run.
[[nodiscard]] std::vector<std::string> command(const RunSpec& r, const Tools& t);

/// `how` with what the run asks of it: an OpenFOAM run its MPI ranks as
/// tasks of one core each, an SPH run one task with its threads (or this
/// machine's cores) as CPUs.
[[nodiscard]] Launcher resources(const RunSpec& r, const Tools& t, Launcher how);

}  // namespace impact::plan

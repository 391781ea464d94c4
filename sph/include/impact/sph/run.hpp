/// \file run.hpp
/// \brief Running a scene: particles, solver, time loop, probes and the HDF5
///        run file (with an XDMF index for ParaView).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "impact/scene/scene.hpp"
#include "impact/sph/observables.hpp"
#include "impact/sph/solver.hpp"

namespace impact::sph {

/// \brief Options of one run.
struct RunOptions {
  std::filesystem::path out_dir = ".";   ///< the run file is <out_dir>/<scene name>.h5
  std::optional<double> end_time;        ///< overrides [run] end_time
  bool progress = true;                  ///< progress line on stderr
  double progress_every_s = 2.;          ///< wall seconds between progress lines
  /// OpenMP threads, instead of the scene's [sph] threads (the results do
  /// not depend on them: each particle's sums run in the same order).
  std::optional<int> threads;
};

/// \brief What a finished run reports.
struct RunSummary {
  std::filesystem::path file;
  std::filesystem::path xdmf;
  long steps = 0;
  double ct_s = 0.;
  double end_time = 0.;
  std::size_t n_fluid = 0, n_boundary = 0;
  std::uint64_t pairs = 0;
  int threads = 1;          ///< OpenMP threads the run took ([sph] threads, or the cores free at its start)
  long removed = 0;         ///< fluid particles removed for leaving the domain box
  FieldPeak peak;           ///< largest field peak over the run
  double peak_time = 0.;
  double mach = 0., mach_time = 0.;  ///< largest Mach number |v| / c0 of the fluid, and when
  double drho = 0., drho_time = 0.;  ///< largest |rho / rho0 - 1| of the fluid, and when
  InflowTally inflow;       ///< what the inflow brought in
  std::string warnings;     ///< one per line (e.g. the density of an artificial sound speed)
};

/// \brief Raised when a run goes bad (non-finite state, collapsed step); the
///        run file is left marked incomplete with the reason.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief Wall x-position where the probes sit: L - probes.x_offset.
[[nodiscard]] double probe_x(const scene::Scene& s);

/// \brief Run the scene to its end time and write the run file.
RunSummary run(const scene::Scene& s, const RunOptions& opt);

}  // namespace impact::sph

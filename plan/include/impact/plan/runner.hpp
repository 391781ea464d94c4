/// \file runner.hpp
/// \brief Runs a command line as a child process: its output into files,
///        its standard error echoed where asked, killed with its process
///        group past a time limit or on an interrupt.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace impact::plan {

/// \brief What to run and where its output goes.
struct Launch {
  std::vector<std::string> argv;
  std::filesystem::path out;  ///< standard output (truncated)
  std::filesystem::path err;  ///< standard error; the same path as `out`: both into one file
  bool echo_err = false;      ///< also copy standard error to this process's, as it comes
  double limit_s = std::numeric_limits<double>::infinity();  ///< wall-clock limit
  /// Killed as hung when neither output file has grown for this long: a
  /// solver that reports its progress (the SPH every 2 s, the OpenFOAM case
  /// every 10 s) is judged by that, however slow a shared machine makes it.
  /// Local runs only (a Slurm job may wait in its queue without output).
  double stall_s = std::numeric_limits<double>::infinity();
};

/// \brief How it ended.
struct Exit {
  int code = -1;             ///< the exit status; -1 when killed, interrupted or ended by a signal
  bool killed = false;       ///< ran past limit_s, or wrote nothing for stall_s
  bool stalled = false;      ///< killed for writing nothing for stall_s
  bool interrupted = false;  ///< SIGINT or SIGTERM reached this process while it ran
  double wall_s = 0.;
};

/// Runs `l` to its end. Throws std::runtime_error when the output files
/// cannot be opened or no process can be made; a program that cannot be
/// executed exits 127 with a message in its standard error.
[[nodiscard]] Exit run_local(const Launch& l);

/// \brief Where a run runs: here, as a child process (`local`), or as a
///        Slurm batch job (`slurm`: one job per run, `sbatch --wait`, the
///        job's standard output and error into the Launch's files; an
///        OpenFOAM run's MPI ranks are the job's tasks).
struct Launcher {
  enum class Kind { local, slurm } kind = Kind::local;
  int tasks = 1;                    ///< slurm: --ntasks (the MPI ranks)
  int cpus_per_task = 1;            ///< slurm: --cpus-per-task (the SPH's threads)
  std::vector<std::string> extra;   ///< slurm: further sbatch options (partition, account, ...)
};

/// "local" or "slurm" (the command lines' --launcher); throws std::invalid_argument otherwise.
[[nodiscard]] Launcher::Kind launcher_kind(const std::string& name);

/// Runs `l` where `how` says. A Slurm job is submitted and waited for; past
/// the limit or on an interrupt it is cancelled (scancel). Throws
/// std::runtime_error when sbatch refuses the job, with its message.
[[nodiscard]] Exit run(const Launch& l, const Launcher& how);

/// SIGINT and SIGTERM set a flag that run_local reads (it then stops the
/// child's process group) instead of ending this process at once.
void catch_interrupts();
[[nodiscard]] bool interrupted() noexcept;
/// Sets the same flag from this process: every run still going stops (a
/// job whose other run has failed).
void interrupt() noexcept;

}  // namespace impact::plan

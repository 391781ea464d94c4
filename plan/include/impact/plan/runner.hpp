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
};

/// \brief How it ended.
struct Exit {
  int code = -1;             ///< the exit status; -1 when killed, interrupted or ended by a signal
  bool killed = false;       ///< ran past limit_s
  bool interrupted = false;  ///< SIGINT or SIGTERM reached this process while it ran
  double wall_s = 0.;
};

/// Runs `l` to its end. Throws std::runtime_error when the output files
/// cannot be opened or no process can be made; a program that cannot be
/// executed exits 127 with a message in its standard error.
[[nodiscard]] Exit run_local(const Launch& l);

/// SIGINT and SIGTERM set a flag that run_local reads (it then stops the
/// child's process group) instead of ending this process at once.
void catch_interrupts();
[[nodiscard]] bool interrupted() noexcept;

}  // namespace impact::plan

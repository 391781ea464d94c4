/// \file pool.hpp
/// \brief Jobs on the machine's cores: each started, in list order, as soon
///        as the jobs it waits for have ended and the cores it asks for are
///        free, so that the runs of several scenes keep every core busy.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace impact::plan {

/// \brief One job of a pool.
struct Job {
  int cores = 1;                   ///< cores it keeps busy (at most the pool's)
  std::vector<std::size_t> after;  ///< jobs (indices into the list) that must end first
  std::function<void()> work;
};

/// \brief Runs `jobs` on `cores` cores, each on a thread of its own.
///
/// A job starts once every job it waits for has ended and its cores are
/// free; the first such job in the list goes first, and a later one may
/// take cores that an earlier one cannot use yet. A job that throws stops
/// the rest: no other job starts, the running ones are told to stop
/// (plan::interrupt, which ends their solver runs), and once they have
/// ended the first failure is rethrown. A job waiting for a job that never
/// comes (an index out of the list, or a cycle) is refused before anything
/// runs (std::invalid_argument).
void run_pool(const std::vector<Job>& jobs, int cores);

/// The cores this process may run on (its CPU affinity), at least 1.
[[nodiscard]] int machine_cores();

}  // namespace impact::plan

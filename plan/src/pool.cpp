/// \file pool.cpp
#include "impact/plan/pool.hpp"

#include <sched.h>

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "impact/plan/runner.hpp"

namespace impact::plan {

namespace {

/// Refuses a list whose waits cannot all be met: an index out of the list,
/// or a cycle (a job that waits, through others, for itself).
void check_waits(const std::vector<Job>& jobs) {
  const std::size_t n = jobs.size();
  for (std::size_t i = 0; i < n; ++i)
    for (const std::size_t a : jobs[i].after)
      if (a >= n || a == i)
        throw std::invalid_argument("job " + std::to_string(i) + " waits for job " + std::to_string(a) +
                                    (a == i ? ", itself" : ", which is not in the list"));
  // Kahn's order: every job must become ready once those before it end.
  std::vector<std::size_t> waiting(n);
  std::vector<std::vector<std::size_t>> next(n);
  for (std::size_t i = 0; i < n; ++i) {
    waiting[i] = jobs[i].after.size();
    for (const std::size_t a : jobs[i].after) next[a].push_back(i);
  }
  std::vector<std::size_t> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (waiting[i] == 0) ready.push_back(i);
  std::size_t seen = 0;
  while (!ready.empty()) {
    const std::size_t i = ready.back();
    ready.pop_back();
    ++seen;
    for (const std::size_t k : next[i])
      if (--waiting[k] == 0) ready.push_back(k);
  }
  if (seen != n) throw std::invalid_argument("the jobs' waits form a cycle");
}

}  // namespace

void run_pool(const std::vector<Job>& jobs, int cores) {
  check_waits(jobs);
  cores = std::max(1, cores);
  const std::size_t n = jobs.size();
  enum class State { waiting, running, done };
  std::vector<State> state(n, State::waiting);
  std::mutex m;
  std::condition_variable changed;
  int free = cores;
  std::size_t running = 0;
  std::exception_ptr failed;
  std::vector<std::jthread> threads;
  threads.reserve(n);

  const auto need = [&](std::size_t i) { return std::clamp(jobs[i].cores, 1, cores); };
  const auto ready = [&](std::size_t i) {
    return state[i] == State::waiting && need(i) <= free &&
           std::all_of(jobs[i].after.begin(), jobs[i].after.end(), [&](std::size_t a) { return state[a] == State::done; });
  };

  std::unique_lock lock(m);
  std::size_t ended = 0;
  while (ended < n) {
    if (!failed) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!ready(i)) continue;
        state[i] = State::running;
        free -= need(i);
        ++running;
        threads.emplace_back([&, i] {
          std::exception_ptr e;
          try {
            jobs[i].work();
          } catch (...) {
            e = std::current_exception();
          }
          const std::lock_guard g(m);
          if (e && !failed) {
            failed = e;
            interrupt();  // the other runs stop
          }
          state[i] = State::done;
          free += need(i);
          --running;
          changed.notify_all();
        });
      }
    }
    if (failed && running == 0) break;
    const std::size_t before = running;
    changed.wait(lock, [&] { return running < before || (failed && running == 0); });
    ended = static_cast<std::size_t>(std::count(state.begin(), state.end(), State::done));
  }
  lock.unlock();
  threads.clear();  // joins
  if (failed) std::rethrow_exception(failed);
}

int machine_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  return ::sched_getaffinity(0, sizeof set, &set) == 0 ? std::max(1, CPU_COUNT(&set))
                                                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace impact::plan

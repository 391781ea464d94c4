/// \file test_pool.cpp
/// \brief The job pool of the main job: no more cores busy than it has, two
///        one-core jobs at once on two cores, a job after those it waits
///        for, a failure that stops the rest and is rethrown, and waits that
///        cannot be met refused before anything runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "impact/plan/pool.hpp"
#include "impact/plan/runner.hpp"

using namespace impact;

TEST(Pool, NeverMoreCoresBusyThanItHasAndEveryJobRuns) {
  std::atomic<int> busy{0}, most{0}, ran{0};
  std::vector<plan::Job> jobs;
  for (int k = 0; k < 24; ++k) {
    const int cores = 1 + k % 3;
    jobs.push_back({cores, {}, [&, cores] {
                      const int now = busy += cores;
                      for (int m = most; now > m && !most.compare_exchange_weak(m, now);) {
                      }
                      std::this_thread::sleep_for(std::chrono::milliseconds(2));
                      busy -= cores;
                      ++ran;
                    }});
  }
  jobs.push_back({8, {}, [&] { ++ran; }});  // more than the pool has: it takes them all
  plan::run_pool(jobs, 3);
  EXPECT_EQ(ran, 25);
  EXPECT_LE(most, 3);
}

TEST(Pool, TwoOneCoreJobsRunAtOnceOnTwoCores) {
  // the first waits for the second to start: run one after the other, it would wait in vain
  std::promise<void> started;
  std::shared_future<void> seen = started.get_future().share();
  bool met = false;
  std::vector<plan::Job> jobs{
      {1, {}, [&] { met = seen.wait_for(std::chrono::seconds(30)) == std::future_status::ready; }},
      {1, {}, [&] { started.set_value(); }},
  };
  plan::run_pool(jobs, 2);
  EXPECT_TRUE(met);
}

TEST(Pool, AJobStartsOnlyAfterTheJobsItWaitsFor) {
  std::mutex m;
  std::vector<int> events;  // +k: job k started, -k: ended (k from 1)
  const auto job = [&](int k) {
    return [&, k] {
      {
        const std::lock_guard g(m);
        events.push_back(k);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      const std::lock_guard g(m);
      events.push_back(-k);
    };
  };
  // 1 and 2 free; 3 after 1; 4 after 2 and 3; 5 after 4
  std::vector<plan::Job> jobs{{1, {}, job(1)}, {1, {}, job(2)}, {1, {0}, job(3)}, {1, {1, 2}, job(4)}, {2, {3}, job(5)}};
  plan::run_pool(jobs, 2);
  const auto at = [&](int e) { return std::find(events.begin(), events.end(), e) - events.begin(); };
  ASSERT_EQ(events.size(), 10u);
  EXPECT_LT(at(-1), at(3));
  EXPECT_LT(at(-2), at(4));
  EXPECT_LT(at(-3), at(4));
  EXPECT_LT(at(-4), at(5));
}

TEST(Pool, AFailureStopsTheRestAndIsRethrownOnceTheRunningOnesEnd) {
  std::atomic<bool> later_ran{false}, saw_stop{false}, other_ended{false};
  std::vector<plan::Job> jobs{
      {1, {}, [] { throw std::runtime_error("run failed"); }},
      {1, {},
       [&] {  // running beside the failure: told to stop
         for (int k = 0; k < 30000 && !plan::interrupted(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(1));
         saw_stop = plan::interrupted();
         other_ended = true;
       }},
      {1, {0}, [&] { later_ran = true; }},
      {1, {1}, [&] { later_ran = true; }},
  };
  try {
    plan::run_pool(jobs, 2);
    FAIL() << "the failure was not rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "run failed");
  }
  EXPECT_TRUE(saw_stop);
  EXPECT_TRUE(other_ended);
  EXPECT_FALSE(later_ran);
}

TEST(Pool, WaitsThatCannotBeMetAreRefusedBeforeAnythingRuns) {
  bool ran = false;
  const auto mark = [&] { ran = true; };
  EXPECT_THROW(plan::run_pool({{1, {}, mark}, {1, {5}, mark}}, 2), std::invalid_argument);
  EXPECT_THROW(plan::run_pool({{1, {}, mark}, {1, {1}, mark}}, 2), std::invalid_argument);
  EXPECT_THROW(plan::run_pool({{1, {}, mark}, {1, {2}, mark}, {1, {1}, mark}}, 2), std::invalid_argument);
  EXPECT_FALSE(ran);
}

/// \file bench_sph.cpp
/// \brief Cost of one predictor-corrector step (two rate evaluations) on the
///        paper's scene at d0 = 0.01, 0.005, 0.0025 m, on 1 and 2 threads:
///        ns per particle-step and pair interactions per second.
#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "impact/scene/scene.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/solver.hpp"

namespace {

impact::scene::Scene scene_at(double d0, int threads, const std::string& front) {
  return impact::scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml",
                             {"sph.d0=" + std::to_string(d0), "sph.threads=" + std::to_string(threads),
                              "sph.front=\"" + front + "\""},
                             "bench");
}

void run(benchmark::State& st, const std::string& front) {
  const double d0s[] = {0.01, 0.005, 0.0025};
  const double d0 = d0s[st.range(0)];
  const int threads = static_cast<int>(st.range(1));
  const auto s = scene_at(d0, threads, front);
  impact::sph::Solver S(s, impact::sph::build_impact(s));
  for (int k = 0; k < 3; ++k) S.step(1.);  // warm up past the first reorder
  const auto pairs0 = S.pair_count();
  const long steps0 = S.steps();
  double seconds = 0.;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    S.step(1.);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double n = static_cast<double>(S.particles().size());
  const double steps = static_cast<double>(S.steps() - steps0);
  st.counters["particles"] = n;
  st.counters["ns_per_particle_step"] = 1e9 * seconds / (steps * n);
  st.counters["pairs_per_s"] = static_cast<double>(S.pair_count() - pairs0) / seconds;
  st.counters["ms_per_step"] = 1e3 * seconds / steps;
}

void BM_Step(benchmark::State& st) { run(st, "none"); }
void BM_StepRiemann(benchmark::State& st) { run(st, "riemann"); }

}  // namespace

BENCHMARK(BM_Step)->ArgsProduct({{0, 1, 2}, {1, 2}})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_StepRiemann)->ArgsProduct({{1}, {2}})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_MAIN();

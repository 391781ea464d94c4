/// \file pair_pass.cpp
/// \brief The SPH pair pass against this machine's limits. Measured here,
///        not quoted: the memory bandwidth (a triad over arrays far larger
///        than the caches, STREAM's count of 24 bytes per element) and the
///        peak double-precision rate (independent fused multiply-adds the
///        compiler vectorises), each on one core and on all. Then, for each
///        shipped term set (the paper's scene, the long-time scheme of the
///        Fr = 2.86 jet, the Lobovsky dam break), one rate evaluation on the
///        pair list as it stands, the predictor's and the corrector's (with
///        the shifting's sums where the scene shifts every particle): ns per pair, pairs
///        per second per core, and the pass's roofline bound, the larger of
///        its compulsory memory traffic over the bandwidth and its
///        arithmetic over the peak.
///
///        The traffic model counts what one pass must stream at least once:
///        per particle its position (16 B), its pair side (the state the
///        terms read, sizeof(PairSide)), its rate read and written
///        (2 sizeof(Rate)) and its list offset (8 B); per list entry the
///        neighbour index (4 B). The arithmetic is the pair's operations
///        counted in the terms' source for each term set (in `main`), a
///        floor: square roots and divisions count as one, and the terms that
///        act on wall pairs only are left out.
///
///   build/bench/pair_pass [--threads N] [--passes K]
#include <CLI/CLI.hpp>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "impact/scene/scene.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/solver.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Triad a = b + s c over n doubles on `threads` threads: the best of `reps` in bytes per second.
double triad_bandwidth(int threads, std::size_t n = std::size_t{1} << 25, int reps = 5) {
  std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) a[i] = 0., b[i] = 1., c[i] = 2.;  // first touch by the thread that uses it
  double best = 0.;
  for (int r = 0; r < reps; ++r) {
    const double s = 0.5 + r;
    const auto t0 = Clock::now();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    best = std::max(best, 24. * static_cast<double>(n) / seconds_since(t0));
  }
  volatile double sink = a[n / 2];
  (void)sink;
  return best;
}

/// Peak flops on `threads` threads: each thread runs 32 independent chains of
/// x = x * m + k (one fused multiply-add, 2 flops) in lanes the compiler
/// vectorises; the best of `reps`.
double peak_flops(int threads, long iters = 20'000'000, int reps = 3) {
  constexpr int kLanes = 32;
  double best = 0.;
  for (int r = 0; r < reps; ++r) {
    double total = 0.;
    const auto t0 = Clock::now();
#pragma omp parallel num_threads(threads) reduction(+ : total)
    {
      alignas(64) double x[kLanes];
      for (int l = 0; l < kLanes; ++l) x[l] = 1. + 1e-3 * l + omp_get_thread_num();
      const double m = 0.999999999, k = 1e-9;
      for (long it = 0; it < iters; ++it) {
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) x[l] = x[l] * m + k;
      }
      for (int l = 0; l < kLanes; ++l) total += x[l];
    }
    const double t = seconds_since(t0);
    volatile double sink = total;
    (void)sink;
    best = std::max(best, 2. * kLanes * static_cast<double>(iters) * threads / t);
  }
  return best;
}

/// A shipped term set: its scene, and the arithmetic of one pair of it.
struct TermSet {
  const char* name;
  const char* scene;
  double flops;  ///< per pair, counted in the terms' source (see the file's comment)
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The SPH pair pass against this machine's memory bandwidth and peak flops (measured).", "pair_pass"};
  int threads = omp_get_num_procs();
  int passes = 20;
  app.add_option("--threads", threads, "Threads of the pair pass and of the all-core figures")->check(CLI::Range(1, 1024));
  app.add_option("--passes", passes, "Rate evaluations timed per term set and pass")->check(CLI::Range(1, 100000));
  CLI11_PARSE(app, argc, argv);

  const double bw1 = triad_bandwidth(1), bwn = triad_bandwidth(threads);
  const double fl1 = peak_flops(1), fln = peak_flops(threads);
  std::printf("machine: %d cores; triad bandwidth %.2f GB/s on 1 core, %.2f GB/s on %d; "
              "peak %.1f GFLOP/s on 1 core, %.1f GFLOP/s on %d (double)\n",
              omp_get_num_procs(), bw1 / 1e9, bwn / 1e9, threads, fl1 / 1e9, fln / 1e9, threads);

  // Operations of one pair visit, counted in sph/include/impact/sph/
  // (rates.hpp, terms.hpp, kernel.hpp, shifting.hpp; each +, -, *, /, sqrt,
  // min and max one): the distance 5; sqrt and 1/r 2; the kernel's F 13
  // (cubic) or 10 (Wendland C2); (v_a - v_b) . r 5; the rates' sums of both
  // particles and the time-step rate 22. Terms: continuity 6, density
  // diffusion 10, pressure 2, viscosity 7, the Riemann momentum dissipation
  // 11, the Riemann continuity dissipation 17 (Lennard-Jones and the Riemann
  // wall's mirrored state act on wall pairs only: not counted). The
  // shifting's sums on the corrector pass: 78 (W, the anti-clumping weight
  // and nine sums for both particles).
  constexpr double kBase = 5 + 2 + 5 + 22, kCubicF = 13, kWendlandF = 10, kShiftSums = 78;
  const std::vector<TermSet> sets = {
      {"paper (impact-c1400)", "/scenes/impact-c1400.toml", kBase + kCubicF + 6 + 10 + 2 + 7 + 11},
      {"long-time (long-fr2.86)", "/scenes/long-fr2.86.toml", kBase + kWendlandF + 6 + 17 + 2 + 7 + 11},
      {"dam break (dambreak-lobovsky)", "/scenes/dambreak-lobovsky.toml", kBase + kWendlandF + 6 + 17 + 2 + 7 + 11},
  };
  std::printf("%-30s %9s %9s %7s %12s %9s %11s %9s %9s %7s\n", "term set", "particles", "pairs", "pass", "ns/pair",
              "Mpair/s/c", "B/pair", "mem ns", "flop ns", "x bound");
  for (const auto& t : sets) {
    const auto s = impact::scene::load(std::string(IMPACT_SOURCE_DIR) + t.scene,
                                       {"sph.threads=" + std::to_string(threads)}, "bench");
    impact::sph::Solver S(s, impact::sph::build_impact(s));
    for (int k = 0; k < 3; ++k) S.step(s.run.end_time);  // past the first reorder
    const double n = static_cast<double>(S.particles().size());
    const double entries = static_cast<double>(S.pair_list_entries());
    const double bytes = n * (16. + sizeof(impact::sph::PairSide) + 2. * sizeof(impact::sph::Rate) + 8.) + 4. * entries;
    for (const bool corrector : {false, true}) {
      (void)S.rate_pass(corrector);  // warm
      std::uint64_t pairs = 0;
      double best = 1e30;
      for (int k = 0; k < passes; ++k) {
        const auto t0 = Clock::now();
        pairs = S.rate_pass(corrector);
        best = std::min(best, seconds_since(t0));
      }
      const double p = static_cast<double>(pairs);
      const bool sums = corrector && s.physics.shifting && s.sph.shifting_scope == impact::scene::ShiftingScope::all;
      const double flops = t.flops + (sums ? kShiftSums : 0.);
      const double mem_ns = 1e9 * bytes / p / bwn, flop_ns = 1e9 * flops / fln;
      const double ns = 1e9 * best / p;
      std::printf("%-30s %9.0f %9.0f %7s %12.2f %9.2f %11.1f %9.2f %9.2f %7.1f\n", t.name, n, p,
                  corrector ? "corr" : "pred", ns, p / best / threads / 1e6, bytes / p, mem_ns, flop_ns,
                  ns / std::max(mem_ns, flop_ns));
    }
  }
  std::printf("ns/pair: the pass's wall time over the pairs within the radius, all threads; Mpair/s/c: per core; "
              "mem ns, flop ns: the roofline bounds per pair (all cores); x bound: measured over the larger\n");
  return 0;
}

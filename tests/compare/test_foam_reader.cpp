/// \file test_foam_reader.cpp
/// \brief read_foam on real OpenFOAM runs of the coarse scene (made by the
///        compare_foam_runs fixture): a straight run, a restarted one and a
///        2-rank one; and its refusals on damaged copies of the straight run.
#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "impact/compare/foam_reader.hpp"
#include "impact/scene/scene.hpp"

namespace fs = std::filesystem;
using impact::compare::read_foam;
using impact::compare::ReadError;
using impact::compare::Record;

namespace {

const fs::path kRuns = FOAM_RUNS_DIR;

/// The runs exist only where OpenFOAM does (tests/needs.sh decides, as for
/// the fixture that makes them): without it each test reports as skipped.
bool foam_available() {
  static const bool ok =
      std::system("bash " NEEDS_SH " compressibleInterFoam blockMesh -- true > /dev/null 2>&1") == 0;
  return ok;
}
#define SKIP_WITHOUT_FOAM() \
  if (!foam_available()) GTEST_SKIP() << "compressibleInterFoam not found on PATH"

const impact::scene::Scene& scene() {
  static const impact::scene::Scene s = impact::scene::load(COARSE_SCENE);
  return s;
}
double pJ() { return scene().p_J(); }
double acoustic_time() { return scene().geometry.h0 / scene().fluid.c0; }

/// Each run is read once.
const Record& run(const std::string& name) {
  static std::map<std::string, Record> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, read_foam(kRuns / name)).first;
  return it->second;
}

/// The end time of the straight run (nSteps deltaT of 2e-4).
double end_time() {
  std::ifstream in(kRuns / "serial" / "system" / "caseSettings");
  for (std::string s; std::getline(in, s);) {
    if (s.rfind("endTime ", 0) == 0) return std::stod(s.substr(8));
  }
  return NAN;
}

/// A copy of the straight run to damage.
fs::path copy_of_serial(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("impact-foam-reader-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::copy(kRuns / "serial", d, fs::copy_options::recursive);
  return d;
}

/// The message of the ReadError that reading dir raises ("" if none).
std::string refusal(const fs::path& dir) {
  try {
    (void)read_foam(dir);
  } catch (const ReadError& e) {
    return e.what();
  }
  return "";
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

}  // namespace

TEST(FoamReader, ReadsTheStraightRun) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run("serial");
  EXPECT_EQ(r.solver, "foam");
  ASSERT_EQ(r.heights.size(), scene().probes.heights.size());
  for (std::size_t k = 0; k < r.heights.size(); ++k)
    EXPECT_NEAR(r.heights[k], scene().probes.heights[k], 1e-12);
  ASSERT_GT(r.t.size(), 10u);
  for (std::size_t i = 1; i < r.t.size(); ++i) EXPECT_GT(r.t[i], r.t[i - 1]);
  EXPECT_NEAR(r.t.back(), end_time(), 1e-12);
  for (const auto* s : {&r.p_max, &r.p_max_x, &r.p_max_y, &r.wall_force, &r.water_volume}) {
    EXPECT_EQ(s->size(), r.t.size());
  }
  ASSERT_EQ(r.probe.size(), r.heights.size());
  for (const auto& p : r.probe) EXPECT_EQ(p.size(), r.t.size());
  // One step per probe sample in this scene (dt > probe interval), one
  // fieldMinMax row per step.
  EXPECT_EQ(r.steps, static_cast<long>(r.t.size()));
  EXPECT_GT(r.ct_s, 0.);
  // Computing time at each sample from the solver log: never decreasing,
  // and within the whole run's CT (which also counts meshing and set-up).
  ASSERT_EQ(r.ct.size(), r.t.size());
  for (std::size_t i = 1; i < r.ct.size(); ++i) EXPECT_GE(r.ct[i], r.ct[i - 1]);
  EXPECT_LE(r.ct.back(), r.ct_s + 1.);
  EXPECT_NE(r.settings.find("ompressibleInterFoam, cells 0.025 m, dt 5.36e-06 s, 1 rank"),
            std::string::npos)
      << r.settings;
  std::printf("%s: %zu samples to %.4g s, %ld steps, CT %.2f s\n", r.settings.c_str(), r.t.size(),
              r.t.back(), r.steps, r.ct_s);
}

// Joukowsky: the bed probe holds rho0 c0 v0 once the impact has built up
// (mean over 0.1 to 0.9 h0/c0, as far as the run goes) and, past the coarse
// mesh's start-up overshoot (from 0.42 h0/c0, the window foam-post uses), in
// every sample.
TEST(FoamReader, BedProbePlateauIsJoukowsky) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run("serial");
  const double ta = acoustic_time();
  double sum = 0.;
  int n = 0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < 0.1 * ta || r.t[i] > 0.9 * ta) continue;
    sum += r.probe[0][i];
    ++n;
    if (r.t[i] >= 0.42 * ta) {
      EXPECT_NEAR(r.probe[0][i] / pJ(), 1., 0.05) << "t = " << r.t[i];
    }
  }
  ASSERT_GT(n, 10);
  std::printf("bed plateau %.4f p_J over %d samples\n", sum / n / pJ(), n);
  EXPECT_NEAR(sum / n / pJ(), 1., 0.05);
}

TEST(FoamReader, FieldPeakBoundsTheProbes) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run("serial");
  const double L = scene().geometry.L, top = scene().geometry.height;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    for (const auto& p : r.probe) EXPECT_GE(r.p_max[i], p[i] - 1e-6 * pJ()) << "t = " << r.t[i];
    EXPECT_GE(r.p_max_x[i], 0.);
    EXPECT_LE(r.p_max_x[i], L);
    EXPECT_GE(r.p_max_y[i], 0.);
    EXPECT_LE(r.p_max_y[i], top);
  }
}

TEST(FoamReader, WaterVolumeIsConservedBeforeTheAcousticTime) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run("serial");
  const double v0 = scene().geometry.h0 * scene().geometry.L;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] <= acoustic_time()) {
      EXPECT_NEAR(r.water_volume[i] / v0, 1., 1e-3) << "t = " << r.t[i];
    }
  }
  // The wall takes the impact: the force per width is of order p_J h0.
  EXPECT_GT(*std::max_element(r.wall_force.begin(), r.wall_force.end()),
            0.5 * pJ() * scene().geometry.h0);
}

TEST(FoamReader, SnapshotsOfTheMidPlane) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run("serial");
  ASSERT_EQ(r.snapshots.size(), 2u);  // run.snapshot_times = [5e-5, 1.5e-4]
  EXPECT_NEAR(r.snapshots[0].t, 5e-5, 0.5 * 5.36e-6);
  EXPECT_NEAR(r.snapshots[1].t, 1.5e-4, 0.5 * 5.36e-6);
  const double cell = scene().foam.cell;
  const auto cells =
      static_cast<std::size_t>(std::lround(scene().geometry.L / cell) *
                               std::lround(scene().geometry.height / cell));
  for (const auto& s : r.snapshots) {
    ASSERT_EQ(s.x.size(), cells);
    for (const auto* f : {&s.y, &s.p, &s.u, &s.v, &s.alpha}) EXPECT_EQ(f->size(), cells);
    ASSERT_EQ(s.type.size(), cells);
    std::size_t water = 0;
    for (std::size_t i = 0; i < cells; ++i) {
      EXPECT_EQ(s.type[i], s.alpha[i] >= 0.5 ? 0u : 3u);
      water += s.type[i] == 0;
    }
    // The water fills h0 L: the cells with alpha >= 0.5 are about h0 L / cell^2.
    const double expected = scene().geometry.h0 * scene().geometry.L / (cell * cell);
    EXPECT_NEAR(static_cast<double>(water) / expected, 1., 0.05);
    EXPECT_GT(*std::max_element(s.p.begin(), s.p.end()), 0.5 * pJ());  // gauge, near the wall
  }
}

// Two start-time folders (0/ and T/), and in T/ the function objects' files
// of a second continuation from T next to those of the first (NAME_T.ext).
// The joined series has the straight run's times and step count. Up to T the
// rows are the same computation as the straight run's and agree exactly;
// after T they differ by what OpenFOAM's restart changes (measured with
// writePrecision 17 too: the same difference, so not the fields' rounding
// but solver state that the time folder does not hold): 1.1e-3 p_J at the
// first step after T, growing to 2.5e-2 p_J at 2e-4 s. The missing state is
// the solver's alpha source dgdt (neither written nor read: set afresh to
// alpha div(phi) on reading, which removes dt dgdt = 6e-4 of water fraction
// from compressed cells in the first step) and the old-time copies of rho,
// alpha.air, the phase densities and K (made only after the first step has
// changed them). So the reader warns when it joins a restart of Debian's
// solver; the suite's own (foam_case/solvers/) writes and reads that state.
TEST(FoamReader, RestartedRunJoinsItsFolders) {
  SKIP_WITHOUT_FOAM();
  const Record& a = run("serial");
  const Record& b = run("restart");
  ASSERT_EQ(b.t.size(), a.t.size());
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.heights, a.heights);
  EXPECT_EQ(b.snapshots.size(), a.snapshots.size());
  for (std::size_t i = 0; i < a.t.size(); ++i) EXPECT_NEAR(b.t[i], a.t[i], 1e-12);
  EXPECT_TRUE(a.warnings.empty());
  // The suite's solver writes and reads the missing state: no warning.
  const bool own = b.settings.starts_with("impactCompressibleInterFoam");
  if (own) {
    EXPECT_TRUE(b.warnings.empty());
  } else {
    ASSERT_EQ(b.warnings.size(), 1u);
    EXPECT_NE(b.warnings[0].find("a restarted run (restarts at t = "), std::string::npos) << b.warnings[0];
  }
  // T: the start-time folder after 0/, holding both continuations' files
  std::string Tname;
  for (const auto& d :
       fs::directory_iterator(kRuns / "restart" / "postProcessing" / "wallProbes")) {
    if (d.path().filename() != "0") Tname = d.path().filename().string();
  }
  ASSERT_FALSE(Tname.empty());
  const fs::path minmax = kRuns / "restart" / "postProcessing" / "pressureMinMax" / Tname;
  ASSERT_TRUE(fs::exists(minmax / "fieldMinMax.dat"));
  ASSERT_TRUE(fs::exists(minmax / ("fieldMinMax_" + Tname + ".dat")));
  const double T = std::stod(Tname);
  double before = 0., first_after = 0., after = 0.;
  for (std::size_t k = 0; k < a.heights.size(); ++k) {
    for (std::size_t i = 0; i < a.t.size(); ++i) {
      const double d = std::abs(b.probe[k][i] - a.probe[k][i]) / pJ();
      if (a.t[i] <= T)
        before = std::max(before, d);
      else
        after = std::max(after, d);
      if (i > 0 && a.t[i - 1] <= T && a.t[i] > T) first_after = std::max(first_after, d);
    }
  }
  std::printf(
      "restarted - straight wall pressure: %.3g p_J up to T = %.6g s, %.3g p_J at the first "
      "step after, %.3g p_J at most after\n",
      before, T, first_after, after);
  EXPECT_EQ(before, 0.);
  if (own) {
    // Round-off at the first step (1e-14 of p), until a cell's pos(alpha)
    // in the pressure equation flips on it (step 33 of 37 here: 7e-5 p_J).
    EXPECT_LT(first_after, 1e-12);
    EXPECT_LT(after, 1e-3);
  } else {
    EXPECT_LT(first_after, 2e-3);
    EXPECT_LT(after, 0.04);
  }
  EXPECT_LT(largest_difference(a.water_volume, b.water_volume) /
                (scene().geometry.h0 * scene().geometry.L),
            1e-4);
}

// The 2-rank run (processor columns in fieldMinMax) agrees with the serial
// one to 1e-4 p_J: the linear solvers are not bitwise the same on a split domain.
TEST(FoamReader, TwoRankRunAgreesWithSerial) {
  SKIP_WITHOUT_FOAM();
  const Record& a = run("serial");
  const Record& b = run("np2");
  ASSERT_EQ(b.t.size(), a.t.size());
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_NE(b.settings.find(", 2 ranks"), std::string::npos) << b.settings;
  for (std::size_t i = 0; i < a.t.size(); ++i) EXPECT_EQ(b.t[i], a.t[i]);
  double probe = 0.;
  for (std::size_t k = 0; k < a.heights.size(); ++k)
    probe = std::max(probe, largest_difference(a.probe[k], b.probe[k]));
  const double peak = largest_difference(a.p_max, b.p_max);
  const double force = largest_difference(a.wall_force, b.wall_force) / scene().geometry.h0;
  std::printf(
      "2-rank - serial: wall pressure %.3g p_J, field peak %.3g p_J, wall force %.3g p_J h0\n",
      probe / pJ(), peak / pJ(), force / pJ());
  EXPECT_LT(probe, 1e-4 * pJ());
  EXPECT_LT(peak, 1e-4 * pJ());
  EXPECT_LT(force, 1e-4 * pJ());
  ASSERT_EQ(b.snapshots.size(), a.snapshots.size());
  for (std::size_t j = 0; j < a.snapshots.size(); ++j) {
    EXPECT_EQ(b.snapshots[j].t, a.snapshots[j].t);
    EXPECT_EQ(b.snapshots[j].x.size(), a.snapshots[j].x.size());
  }
}

// ---------------------------------------------------------------------------
// Refusals, each naming what is wrong.

TEST(FoamReaderRefuses, MissingFolder) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = kRuns / "no-such-run";
  const std::string m = refusal(d);
  EXPECT_NE(m.find(d.string()), std::string::npos) << m;
}

TEST(FoamReaderRefuses, RunWithoutCompleteMarker) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_serial("incomplete");
  fs::remove(d / "COMPLETE");
  const std::string m = refusal(d);
  EXPECT_NE(m.find((d / "COMPLETE").string()), std::string::npos) << m;
  EXPECT_NE(m.find("not complete"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(FoamReaderRefuses, ProbeFileCutMidLine) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_serial("cut");
  const fs::path f = d / "postProcessing/wallProbes/0/p";
  std::string text;
  {
    std::ifstream in(f, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Cut in the middle of the line that holds the middle of the file.
  const std::size_t mid = text.size() / 2, start = text.rfind('\n', mid) + 1;
  const std::size_t line = static_cast<std::size_t>(std::count(
                               text.begin(), text.begin() + static_cast<long>(start), '\n')) +
                           1;
  const std::size_t cut = start + (text.find('\n', mid) - start) / 2;
  std::ofstream(f, std::ios::binary | std::ios::trunc) << text.substr(0, cut);
  const std::string m = refusal(d);
  EXPECT_NE(m.find(f.string() + ":" + std::to_string(line) + ":"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(FoamReaderRefuses, SeriesThatStopsShort) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_serial("short");
  const fs::path f = d / "postProcessing/pressureMinMax/0/fieldMinMax.dat";
  std::vector<std::string> lines;
  {
    std::ifstream in(f);
    for (std::string s; std::getline(in, s);) lines.push_back(s);
  }
  {
    std::ofstream out(f, std::ios::trunc);
    for (std::size_t i = 0; i + 3 < lines.size(); ++i)
      out << lines[i] << '\n';  // the last 3 steps lost
  }
  const std::string m = refusal(d);
  EXPECT_NE(m.find((d / "postProcessing/pressureMinMax").string()), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(FoamReaderRefuses, MissingFunctionObjectFile) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_serial("noforce");
  fs::remove(d / "postProcessing/wallForce/0/surfaceFieldValue.dat");
  const std::string m = refusal(d);
  EXPECT_NE(m.find((d / "postProcessing/wallForce").string()), std::string::npos) << m;
  EXPECT_NE(m.find("surfaceFieldValue.dat"), std::string::npos) << m;
  fs::remove_all(d);
}

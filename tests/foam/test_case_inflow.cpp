/// \file test_case_inflow.cpp
/// \brief The incompressible case (interFoam, the inlet at x = 0) on the tiny
///        long-term scene, run by foam_case/Allrun (the foam_inflow fixture)
///        and read by read_foam: the physics against the references (the
///        water volume grows by the inflow v0 h0 t, the water rises at the
///        wall, the reflected bore's depth, speed and wall force are the
///        shallow-water jump's), the mesh against caseSettings, and the
///        reader's refusals on damaged copies of the run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "impact/foam/case_dict.hpp"
#include "impact/compare/foam_reader.hpp"
#include "impact/compare/reference.hpp"
#include "impact/scene/scene.hpp"

namespace fs = std::filesystem;
using impact::compare::read_foam;
using impact::compare::ReadError;
using impact::compare::Record;

namespace {

const fs::path kRun = INFLOW_RUN_DIR;

/// The run exists only where OpenFOAM does (tests/needs.sh decides, as for
/// the fixture that makes it): without it each test reports as skipped.
bool foam_available() {
  static const bool ok =
      std::system("bash " NEEDS_SH " interFoam blockMesh setExprBoundaryFields -- true > /dev/null 2>&1") == 0;
  return ok;
}
#define SKIP_WITHOUT_FOAM() \
  if (!foam_available()) GTEST_SKIP() << "interFoam not found on PATH"

const impact::scene::Scene& scene() {
  static const impact::scene::Scene s = impact::scene::load(INFLOW_SCENE);
  return s;
}
const Record& run() {
  static const Record r = read_foam(kRun);
  return r;
}
impact::compare::Bore bore() {
  const auto& s = scene();
  return impact::compare::reflected_bore(s.geometry.h0, s.geometry.v0, s.fluid.g, s.fluid.rho0);
}

/// The first time the series rises through level (linear between samples).
std::optional<double> first_crossing(const std::vector<double>& t, const std::vector<double>& f, double level) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (f[i - 1] < level && f[i] >= level) return t[i - 1] + (level - f[i - 1]) / (f[i] - f[i - 1]) * (t[i] - t[i - 1]);
  return std::nullopt;
}

/// Mean of f over t0 <= t <= t1.
double mean(const std::vector<double>& t, const std::vector<double>& f, double t0, double t1) {
  double s = 0.;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) s += f[i], ++n;
  return n ? s / n : NAN;
}

/// The numbers of a one-line caseSettings list, read with the suite's one
/// caseSettings reader.
std::vector<double> settings_list(const fs::path& cs, const std::string& key) {
  const auto w = impact::foam::read_list(cs, key);
  std::vector<double> v;
  if (w)
    for (const auto& x : *w) v.push_back(std::stod(x));
  return v;
}

/// A copy of the run to damage.
fs::path copy_of_run(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("impact-foam-inflow-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::copy(kRun, d, fs::copy_options::recursive);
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

/// Keep the first lines of a file but the last n.
void drop_last_lines(const fs::path& f, std::size_t n) {
  std::vector<std::string> lines;
  {
    std::ifstream in(f);
    for (std::string s; std::getline(in, s);) lines.push_back(s);
  }
  std::ofstream out(f, std::ios::trunc);
  for (std::size_t i = 0; i + n < lines.size(); ++i) out << lines[i] << '\n';
}

}  // namespace

TEST(FoamInflow, ReadsTheRunOnTheSampleGrid) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run();
  const auto& s = scene();
  const double dt = s.probes.interval;
  const auto n = static_cast<std::size_t>(std::lround(s.run.end_time / dt));
  ASSERT_EQ(r.t.size(), n);
  // Sample i + 1 is the step nearest (i + 1) dt, the steps at most dt long;
  // the end is landed on.
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(r.t[i], static_cast<double>(i + 1) * dt, 0.5 * dt) << i;
  for (std::size_t i = 1; i < n; ++i) EXPECT_GT(r.t[i], r.t[i - 1]) << i;
  EXPECT_NEAR(r.t.back(), s.run.end_time, 1e-9 * dt);
  for (const auto* f : {&r.p_max, &r.wall_force, &r.water_volume, &r.runup, &r.ct}) EXPECT_EQ(f->size(), n);
  ASSERT_EQ(r.probe.size(), s.probes.heights.size());
  for (const auto& p : r.probe) EXPECT_EQ(p.size(), n);
  EXPECT_TRUE(r.water_mass.empty());
  EXPECT_TRUE(r.area_at_floor.empty());
  ASSERT_EQ(r.gauge_x, s.probes.gauges);
  ASSERT_EQ(r.gauge_depth.size(), r.gauge_x.size());
  for (const auto& d : r.gauge_depth) EXPECT_EQ(d.size(), n);
  EXPECT_GT(r.steps, static_cast<long>(n) / 2);
  for (std::size_t i = 1; i < r.ct.size(); ++i) EXPECT_GE(r.ct[i], r.ct[i - 1]);
  EXPECT_NE(r.settings.find("interFoam, cells 0.01 m near the water, adaptive dt (Courant 0.5), 1 rank"),
            std::string::npos)
      << r.settings;
  // Snapshots at the step nearest each of the scene's times, every cell
  ASSERT_EQ(r.snapshots.size(), s.run.snapshot_times.size());
  const auto edges = settings_list(kRun / "system/caseSettings", "yEdges");
  for (std::size_t k = 0; k < r.snapshots.size(); ++k) {
    EXPECT_NEAR(r.snapshots[k].t, s.run.snapshot_times[k], 0.5 * dt);
    EXPECT_EQ(r.snapshots[k].x.size(), static_cast<std::size_t>(std::lround(s.geometry.L / s.foam.cell)) * (edges.size() - 1));
  }
  std::printf("%s: %zu samples to %.4g s, %ld steps, CT %.2f s\n", r.settings.c_str(), r.t.size(), r.t.back(),
              r.steps, r.ct_s);
}

// blockMesh's rows are those caseSettings lists: square cells to yFine, the
// graded rows above.
TEST(FoamInflow, MeshRowsAreTheCaseSettingsEdges) {
  SKIP_WITHOUT_FOAM();
  const auto edges = settings_list(kRun / "system/caseSettings", "yEdges");
  std::ifstream in(kRun / "constant/polyMesh/points");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::regex point(R"(\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\))");
  std::set<double> ys;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), point); it != std::sregex_iterator(); ++it)
    ys.insert(std::round(std::stod((*it)[2]) * 1e8) / 1e8);
  ASSERT_EQ(ys.size(), edges.size());
  std::size_t j = 0;
  for (double y : ys) EXPECT_NEAR(y, edges[j++], 1e-7) << "edge " << j - 1;
  EXPECT_GT(edges.size() - 1, static_cast<std::size_t>(std::lround(0.2 / scene().foam.cell)));  // graded above 0.2 m
}

// The inlet supplies v0 h0 per width: the water volume is h0 L + v0 h0 t.
TEST(FoamInflow, WaterVolumeGrowsByTheInflow) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run();
  const auto& g = scene().geometry;
  double worst = 0.;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < 0.1) continue;
    const double inflow = g.v0 * g.h0 * r.t[i];
    worst = std::max(worst, std::abs(r.water_volume[i] - g.h0 * g.L - inflow) / inflow);
  }
  std::printf("water volume - h0 L against v0 h0 t, from 0.1 s: largest difference %.3g %%\n", 100. * worst);
  EXPECT_LE(worst, 0.02);
}

// The water stopped at the wall stands at the jump depth h1 there: the
// run-up (top of the highest wet wall cell) within a cell of it at the end,
// and the wall force the hydrostatic rho0 g h1^2 / 2.
TEST(FoamInflow, WaterRisesAtTheWallToTheBoreDepth) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run();
  const auto& s = scene();
  const auto b = bore();
  EXPECT_GT(*std::max_element(r.runup.begin(), r.runup.end()), s.geometry.h0 + 0.5 * (b.h1 - s.geometry.h0));
  EXPECT_NEAR(r.runup.back(), b.h1, s.foam.cell);
  const double force = mean(r.t, r.wall_force, r.t.back() - 0.3, r.t.back());
  std::printf("wall force over the last 0.3 s %.2f N/m, rho0 g h1^2/2 = %.2f N/m (h1 = %.4f m)\n", force,
              b.wall_force, b.h1);
  EXPECT_NEAR(force / b.wall_force, 1., 0.05);
}

// The reflected bore passes the gauges (0.5 m and 1 m from the wall) at the
// jump's speed w, the water behind it at the depth h1.
TEST(FoamInflow, ReflectedBoreHasTheJumpDepthAndSpeed) {
  SKIP_WITHOUT_FOAM();
  const Record& r = run();
  const auto& g = scene().geometry;
  const auto b = bore();
  ASSERT_EQ(r.gauge_x.size(), 2u);
  const double level = 0.5 * (g.h0 + b.h1);
  const auto t_near = first_crossing(r.t, r.gauge_depth[0], level);
  const auto t_far = first_crossing(r.t, r.gauge_depth[1], level);
  ASSERT_TRUE(t_near && t_far) << "the bore did not pass both gauges";
  const double speed = std::abs(r.gauge_x[0] - r.gauge_x[1]) / (*t_far - *t_near);
  // behind the bore at the near gauge, from 0.3 s after it passed (the
  // undular front's first crest has gone by) to the end
  const double depth = mean(r.t, r.gauge_depth[0], *t_near + 0.3, r.t.back());
  std::printf("bore at x = %g m at %.3f s, x = %g m at %.3f s: %.3f m/s (w = %.3f); depth behind %.4f m (h1 = %.4f)\n",
              r.gauge_x[0], *t_near, r.gauge_x[1], *t_far, speed, b.speed, depth, b.h1);
  EXPECT_NEAR(speed / b.speed, 1., 0.10);
  EXPECT_NEAR(depth / b.h1, 1., 0.05);
  // upstream of the bore the inflow depth h0 is undisturbed
  EXPECT_NEAR(r.gauge_depth[1][static_cast<std::size_t>(0.5 * static_cast<double>(r.t.size()))], g.h0, 0.05 * g.h0);
}

// Refusals, each naming what is wrong.

TEST(FoamInflowRefuses, GaugeSeriesThatStopsShort) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_run("short");
  drop_last_lines(d / "postProcessing/waterGauges/0/alpha.water", 1);  // the sample at endTime lost
  const std::string m = refusal(d);
  EXPECT_NE(m.find((d / "postProcessing/waterGauges").string()), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(FoamInflowRefuses, ForceSeriesWithASampleMissing) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_run("gap");
  const fs::path f = d / "postProcessing/wallForce/0/surfaceFieldValue.dat";
  std::vector<std::string> lines;
  {
    std::ifstream in(f);
    for (std::string s; std::getline(in, s);) lines.push_back(s);
  }
  lines.erase(lines.begin() + static_cast<long>(lines.size() / 2));
  {
    std::ofstream out(f, std::ios::trunc);
    for (const auto& l : lines) out << l << '\n';
  }
  const std::string m = refusal(d);
  EXPECT_NE(m.find((d / "postProcessing/wallForce").string()), std::string::npos) << m;
  EXPECT_NE(m.find("samples missing"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(FoamInflowRefuses, MissingGaugeFolder) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_run("nogauges");
  fs::remove_all(d / "postProcessing/waterGauges");
  const std::string m = refusal(d);
  EXPECT_NE(m.find((d / "postProcessing/waterGauges").string() + ": missing folder"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(FoamInflowRefuses, CaseSettingsWithoutTheCellEdges) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_run("noedges");
  const fs::path cs = d / "system/caseSettings";
  std::vector<std::string> lines;
  {
    std::ifstream in(cs);
    for (std::string s; std::getline(in, s);)
      if (s.rfind("yEdges ", 0) != 0) lines.push_back(s);
  }
  {
    std::ofstream out(cs, std::ios::trunc);
    for (const auto& l : lines) out << l << '\n';
  }
  const std::string m = refusal(d);
  EXPECT_NE(m.find(cs.string() + ": no list yEdges"), std::string::npos) << m;
  fs::remove_all(d);
}

TEST(FoamInflowRefuses, RunWithoutCompleteMarker) {
  SKIP_WITHOUT_FOAM();
  const fs::path d = copy_of_run("incomplete");
  fs::remove(d / "COMPLETE");
  const std::string m = refusal(d);
  EXPECT_NE(m.find("not complete"), std::string::npos) << m;
  fs::remove_all(d);
}

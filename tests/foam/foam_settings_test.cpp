/// \file foam_settings_test.cpp
/// \brief foam-settings writes the scene's numbers into caseSettings, and
///        refuses a bad scene with the scene library's own message; --help and
///        the exit code of each kind of error (impact/scene/exit_codes.hpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "case_settings.hpp"
#include "impact/foam/case_dict.hpp"
#include "impact/scene/exit_codes.hpp"
#include "impact/scene/scene.hpp"

namespace {

using impact::foam::case_settings;
namespace scene = impact::scene;

/// A generated dictionary, read with the suite's one reader of caseSettings
/// (impact/foam/case_dict.hpp), as compare and the case's scripts read it.
struct Dict {
  std::string text;
  /// The scalar entry `key value;` as written (throws when absent).
  [[nodiscard]] std::string at(const std::string& key) const {
    std::istringstream in(text);
    const auto e = impact::foam::parse_entries(in);
    const auto it = e.find(key);
    if (it == e.end()) throw std::runtime_error("caseSettings has no " + key);
    return it->second;
  }
  [[nodiscard]] bool contains(const std::string& key) const {
    std::istringstream in(text);
    return impact::foam::parse_entries(in).contains(key);
  }
};
Dict entries(const std::string& text) { return {text}; }

double number(const Dict& d, const std::string& key) { return std::stod(d.at(key)); }

std::vector<double> list(const Dict& d, const std::string& key) {
  std::istringstream in(d.text);
  const auto w = impact::foam::parse_list(in, key);
  if (!w) throw std::runtime_error("caseSettings has no list " + key);
  std::vector<double> v;
  for (const auto& x : *w) v.push_back(std::stod(x));
  return v;
}

/// Runs a command, returning its exit status and its stdout and stderr
/// together (stdout only, stderr dropped, with `merge = false`).
std::pair<int, std::string> run(const std::string& cmd, bool merge = true) {
  std::string out;
  FILE* p = popen((cmd + (merge ? " 2>&1" : " 2>/dev/null")).c_str(), "r");
  if (!p) return {-1, out};
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

void expect_rel(double got, double want, double tol = 1e-9) {
  EXPECT_NEAR(got, want, tol * std::max(1e-300, std::abs(want)));
}

class PaperScene : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperScene, CaseSettingsCarryTheSceneNumbers) {
  const scene::Scene s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/" + GetParam());
  const auto e = entries(case_settings(s));
  expect_rel(number(e, "h0"), s.geometry.h0);
  expect_rel(number(e, "v0"), s.geometry.v0);
  expect_rel(number(e, "L"), s.geometry.L);
  expect_rel(number(e, "c0"), s.fluid.c0);
  expect_rel(number(e, "rho0"), s.fluid.rho0);
  expect_rel(number(e, "nu"), s.fluid.nu);
  expect_rel(number(e, "g"), s.fluid.g);
  expect_rel(number(e, "pJ"), s.p_J());
  expect_rel(number(e, "cell"), s.foam.cell);
  expect_rel(number(e, "airLayer"), s.geometry.height - s.geometry.h0);
  expect_rel(number(e, "yTop"), s.geometry.height);
  EXPECT_EQ(number(e, "nx"), std::round(s.geometry.L / s.foam.cell));
  EXPECT_EQ(number(e, "ny"), std::round(s.geometry.height / s.foam.cell));
  expect_rel(number(e, "zThick"), s.foam.cell);
  EXPECT_EQ(number(e, "wallRamp"), s.foam.wall_ramp_cells * s.foam.cell);
  // Fixed time step and end time: whole steps, within half a step of the scene.
  const double dt = number(e, "deltaT");
  if (s.foam.dt > 0.) expect_rel(dt, s.foam.dt);
  else expect_rel(dt, 0.3 * s.foam.cell / s.fluid.c0);  // [foam] dt unset: Courant 0.3 at the sound speed
  const double n = number(e, "nSteps");
  expect_rel(number(e, "endTime"), n * dt);
  EXPECT_LE(std::abs(number(e, "endTime") - s.run.end_time), 0.5 * dt);
  // Water: perfectFluid rho = rho0' + p / (R T) has sound speed c0 and rho0 at pAmb.
  const double R = number(e, "waterR"), T = number(e, "TAmb"), pAmb = number(e, "pAmb");
  expect_rel(std::sqrt(R * T), s.fluid.c0);
  expect_rel(number(e, "waterRho0") + pAmb / (R * T), s.fluid.rho0);
  expect_rel(number(e, "waterMu"), s.fluid.rho0 * s.fluid.nu);
  // Probes: the scene's heights, on the wall face, sampled at the scene interval.
  const auto heights = list(e, "probeHeights");
  ASSERT_EQ(heights.size(), s.probes.heights.size());
  for (std::size_t i = 0; i < heights.size(); ++i) expect_rel(heights[i], s.probes.heights[i]);
  expect_rel(number(e, "probeInterval"), s.probes.interval);
  EXPECT_LE(number(e, "probeEvery") * dt, s.probes.interval * (1 + 1e-9));
  // Snapshots: the scene's times.
  const auto snaps = list(e, "snapshotTimes");
  ASSERT_EQ(snaps.size(), s.run.snapshot_times.size());
  for (std::size_t i = 0; i < snaps.size(); ++i) expect_rel(snaps[i], s.run.snapshot_times[i]);
  // Run checks: the Courant limit as given, the pressure limits absolute.
  expect_rel(number(e, "checkCourantMax"), s.checks.courant_max);
  expect_rel(number(e, "checkPressureMax"), pAmb + s.checks.pressure_max * s.p_J());
  EXPECT_EQ(number(e, "checkPressureMin"), 0.);
  EXPECT_EQ(e.at("solver"), "compressibleInterFoam");
}

INSTANTIATE_TEST_SUITE_P(Scenes, PaperScene, ::testing::Values("impact-c1400.toml", "impact-c700.toml"));

/// The long-term scenes: interFoam, gauge pressure, the adaptive step
/// sampled at the scene's interval, square cells up to the fine region's top
/// and rows growing gently above it.
class LongScene : public ::testing::TestWithParam<const char*> {};

TEST_P(LongScene, CaseSettingsCarryTheSceneNumbers) {
  const scene::Scene s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/" + GetParam());
  const auto e = entries(case_settings(s));
  const auto& g = s.geometry;
  EXPECT_EQ(e.at("solver"), "interFoam");
  EXPECT_EQ(number(e, "pAmb"), 0.);
  expect_rel(number(e, "rho0"), s.fluid.rho0);
  expect_rel(number(e, "nu"), s.fluid.nu);
  expect_rel(number(e, "rhoAir"), 1.2);
  expect_rel(number(e, "nuAir"), 1.48e-5);
  expect_rel(number(e, "sigma"), 0.07);
  expect_rel(number(e, "flowRate"), g.v0 * g.h0);
  expect_rel(number(e, "maxCo"), s.foam.courant);
  expect_rel(number(e, "maxAlphaCo"), s.foam.courant);
  // Samples at the scene's interval, the end a whole number of them.
  const double interval = number(e, "sampleInterval");
  expect_rel(interval, s.probes.interval);
  expect_rel(number(e, "endTime"), number(e, "nSamples") * interval);
  EXPECT_LE(std::abs(number(e, "endTime") - s.run.end_time), 0.5 * interval);
  EXPECT_LT(number(e, "deltaT"), interval);
  for (double t : list(e, "snapshotTimes")) EXPECT_NEAR(t / interval, std::round(t / interval), 1e-6) << t;
  EXPECT_EQ(list(e, "snapshotTimes").size(), s.run.snapshot_times.size());
  // The mesh: square cells of [foam] cell up to yFine, which covers the
  // water and its bulk run-up; above it each row at most 1.1 times the one
  // below, the top one at most 10 cells tall.
  const double dx = s.foam.cell, head = g.v0 * g.v0 / (2. * s.fluid.g);
  const auto edges = list(e, "yEdges");
  const double y_fine = number(e, "yFine");
  ASSERT_EQ(edges.size(), number(e, "ny") + 1);
  EXPECT_EQ(number(e, "nx"), std::round(g.L / dx));
  EXPECT_EQ(number(e, "nCells"), number(e, "nx") * number(e, "ny"));
  EXPECT_EQ(number(e, "nyWater") + number(e, "nyAir"), number(e, "ny"));
  EXPECT_EQ(edges.front(), 0.);
  expect_rel(edges.back(), g.height);
  EXPECT_GE(y_fine, std::min(g.height, g.h0 + std::max(g.h0, head)) - 1e-9);
  EXPECT_LT(y_fine, g.h0 + std::max(g.h0, head) + dx);
  for (std::size_t j = 1; j < edges.size(); ++j) {
    const double h = edges[j] - edges[j - 1];
    if (edges[j] <= y_fine + 1e-9) {
      EXPECT_NEAR(h, dx, 1e-9) << "row " << j;
    } else {
      EXPECT_GE(h, dx * (1. - 1e-9)) << "row " << j;
      EXPECT_LE(h, 1.1 * (edges[j - 1] - edges[j - 2]) * (1. + 1e-9)) << "row " << j;
      EXPECT_LE(h, 10. * dx * (1. + 1e-9)) << "row " << j;
    }
  }
  EXPECT_NEAR(edges[static_cast<std::size_t>(number(e, "nyWater"))], g.h0, 1e-9);
  // Gauges: the scene's x, read in the column of cells holding each.
  const auto gx = list(e, "gaugeX"), cx = list(e, "gaugeCellX");
  ASSERT_EQ(gx.size(), s.probes.gauges.size());
  ASSERT_EQ(cx.size(), gx.size());
  for (std::size_t k = 0; k < gx.size(); ++k) {
    expect_rel(gx[k], s.probes.gauges[k]);
    EXPECT_LE(std::abs(cx[k] - gx[k]), 0.5 * dx + 1e-9);
  }
  // Run checks: the pressure band from the hydrostatic and dynamic scales.
  const double scale = s.fluid.rho0 * s.fluid.g * g.height + s.fluid.rho0 * g.v0 * g.v0;
  expect_rel(number(e, "checkPressureMax"), s.checks.pressure_max * scale);
  expect_rel(number(e, "checkPressureMin"), -s.checks.pressure_max * scale);
  expect_rel(number(e, "checkCourantMax"), s.checks.courant_max);
}

/// The solution settings: the case's own defaults unless the scene sets
/// them, and the scene's values when it does.
TEST(FoamSettings, SolutionSettingsFromTheScene) {
  const std::string dir = std::string(IMPACT_SOURCE_DIR) + "/scenes/";
  const auto paper = entries(case_settings(scene::load(dir + "impact-c1400.toml")));
  EXPECT_EQ(number(paper, "pTolerance"), 1e-9);
  EXPECT_EQ(number(paper, "nCorrectors"), 1);
  EXPECT_EQ(paper.at("ddtScheme"), "Euler");
  const auto fr01 = entries(case_settings(scene::load(dir + "long-fr0.1.toml")));
  EXPECT_EQ(number(fr01, "pTolerance"), 1e-6);
  EXPECT_EQ(number(fr01, "nCorrectors"), 2);
  const auto set = entries(case_settings(scene::load(
      dir + "impact-c1400.toml", {"foam.p_tolerance=1e-7", "foam.correctors=3", "foam.ddt=\"CrankNicolson\""})));
  EXPECT_EQ(number(set, "pTolerance"), 1e-7);
  EXPECT_EQ(number(set, "nCorrectors"), 3);
  EXPECT_EQ(set.at("ddtScheme"), "CrankNicolson 0.9");
}

INSTANTIATE_TEST_SUITE_P(Scenes, LongScene, ::testing::Values("long-fr0.1.toml", "long-fr2.86.toml"));

TEST(FoamSettings, LongTermMeshSizes) {
  // Fr = 0.1: 6 m x 1 m of square 0.01 m cells; Fr = 2.86: 8 m x 10 m, square
  // 0.02 m cells to 2.56 m, graded above: 89,200 cells instead of 200,000.
  const auto fr01 = entries(case_settings(scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/long-fr0.1.toml")));
  EXPECT_EQ(number(fr01, "nCells"), 60000);
  EXPECT_EQ(fr01.at("airGrading"), "1");
  const auto fr286 = entries(case_settings(scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/long-fr2.86.toml")));
  EXPECT_EQ(number(fr286, "nCells"), 89200);
  expect_rel(number(fr286, "yFine"), 2.56);
}

TEST(FoamSettings, InflowNeedsTheIncompressibleCase) {
  scene::Scene s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml");
  s.physics.inflow = true;
  scene::validate(s);
  try {
    (void)case_settings(s);
    FAIL() << "an inflow in the compressible case was accepted";
  } catch (const scene::SceneError& err) {
    EXPECT_NE(std::string(err.what()).find("[physics] inflow = true"), std::string::npos) << err.what();
  }
  scene::Scene l = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/long-fr0.1.toml");
  l.physics.inflow = false;
  scene::validate(l);
  try {
    (void)case_settings(l);
    FAIL() << "an incompressible case without inflow was accepted";
  } catch (const scene::SceneError& err) {
    EXPECT_NE(std::string(err.what()).find("inflow = true"), std::string::npos) << err.what();
  }
}

TEST(FoamSettings, ASceneChangedInCodeIsValidatedByTheCase) {
  // A scene changed after load reaches the case's settings checked: a cell
  // no file may give is refused with the key named.
  scene::Scene s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml");
  s.foam.cell = -0.01;
  try {
    (void)case_settings(s);
    FAIL() << "a negative cell size was accepted";
  } catch (const scene::SceneError& err) {
    EXPECT_NE(std::string(err.what()).find("[foam] cell"), std::string::npos) << err.what();
  }
}

TEST(FoamSettings, TankClosesTheBackEndAndFillsTheColumn) {
  const auto tank = scene::load(std::string(IMPACT_SOURCE_DIR) + "/tests/regression/tiny-dam.toml");
  const auto e = entries(case_settings(tank));
  EXPECT_EQ(e.at("solver"), "interFoam");
  EXPECT_EQ(e.at("back"), "wall");
  EXPECT_EQ(e.at("backPatch"), "wall");
  expect_rel(number(e, "column"), 0.05);
  expect_rel(number(e, "L"), 0.3);
  // The open channel's inlet stays a patch.
  const auto fr01 = entries(case_settings(scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/long-fr0.1.toml")));
  EXPECT_EQ(fr01.at("back"), "open");
  EXPECT_EQ(fr01.at("backPatch"), "patch");
  // A column that ends inside a cell, and a compressible tank, are refused.
  try {
    (void)case_settings(scene::load(std::string(IMPACT_SOURCE_DIR) + "/tests/regression/tiny-dam.toml",
                                    {"foam.cell=0.004", "geometry.column=0.05"}));
    FAIL() << "a column of 12.5 cells was accepted";
  } catch (const scene::SceneError& err) {
    EXPECT_NE(std::string(err.what()).find("[geometry] column"), std::string::npos) << err.what();
  }
  scene::Scene c = tank;
  c.physics.compressible = true;
  c.geometry.v0 = 0.5;
  c.foam.courant = 0.5;
  try {
    (void)case_settings(c);
    FAIL() << "a compressible tank was accepted";
  } catch (const scene::SceneError& err) {
    EXPECT_NE(std::string(err.what()).find("a tank runs with interFoam"), std::string::npos) << err.what();
  }
}

TEST(FoamSettings, EndAndTimeStepOverridesChangeOnlyTheCase) {
  const std::string scene_file = std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml";
  const auto [rc, out] = run(std::string(FOAM_SETTINGS_BIN) + " " + scene_file + " --end 2e-4 --dt 1e-6");
  ASSERT_EQ(rc, 0) << out;
  const auto e = entries(out);
  expect_rel(number(e, "deltaT"), 1e-6);
  EXPECT_EQ(number(e, "nSteps"), 200);
  expect_rel(number(e, "endTime"), 2e-4);
  EXPECT_TRUE(list(e, "snapshotTimes").empty());  // all past the end
  expect_rel(number(e, "c0"), 1400.);
}

TEST(FoamSettings, BadSceneIsRefusedWithTheSceneLibraryMessage) {
  const std::string bad = std::string(FOAM_TEST_DIR) + "/bad-cell.toml";
  std::string want;
  try {
    (void)scene::load(bad);
    FAIL() << bad << " was accepted by the scene library";
  } catch (const scene::SceneError& err) {
    want = err.what();
  }
  const auto [rc, out] = run(std::string(FOAM_SETTINGS_BIN) + " " + bad);
  EXPECT_EQ(rc, impact::kExitBadScene) << out;
  EXPECT_NE(out.find(want), std::string::npos) << "expected: " << want << "\ngot: " << out;
}

TEST(FoamSettings, BadOverrideIsRefusedWithTheSceneLibraryMessage) {
  const std::string file = std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml";
  const std::vector<std::string> overrides{"fluid.c0=-1.0"};
  std::string want;
  try {
    (void)scene::load(file, overrides);
    FAIL() << "c0 = -1 was accepted by the scene library";
  } catch (const scene::SceneError& err) {
    want = err.what();
  }
  const auto [rc, out] = run(std::string(FOAM_SETTINGS_BIN) + " " + file + " --set " + overrides[0]);
  EXPECT_EQ(rc, impact::kExitBadScene) << out;
  EXPECT_NE(out.find(want), std::string::npos) << "expected: " << want << "\ngot: " << out;
}

TEST(FoamSettings, HelpPrintsTheUsage) {
  const auto [rc, out] = run(std::string(FOAM_SETTINGS_BIN) + " --help", false);
  EXPECT_EQ(rc, impact::kExitOk);
  EXPECT_NE(out.find("Usage: foam-settings [OPTIONS] SCENE"), std::string::npos) << out;
  for (const char* opt : {"--out", "--end", "--dt", "--set"}) EXPECT_NE(out.find(opt), std::string::npos) << opt;
}

TEST(FoamSettings, ExitCodeNamesTheKindOfError) {
  const std::string bin = std::string(FOAM_SETTINGS_BIN) + " ";
  const std::string scene_file = std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml";
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const std::vector<Case> cases{
      {"", impact::kExitUsage, "SCENE is required"},
      {scene_file + " --fast", impact::kExitUsage, "--fast: unknown option"},
      {scene_file + " " + scene_file, impact::kExitUsage, "only one scene file"},
      {scene_file + " --dt", impact::kExitUsage, "--dt needs a value"},
      {scene_file + " --end -1", impact::kExitUsage, "--end -1: expected a positive number"},
      {scene_file + " --dt 0", impact::kExitUsage, "--dt 0: expected a positive number"},
      {scene_file + " --set foam.cell", impact::kExitUsage, "override 'foam.cell': expected table.key=value"},
      {std::string(FOAM_TEST_DIR) + "/no-such.toml", impact::kExitBadScene, "no-such.toml: cannot open scene file"},
      {scene_file + " --set foam.nope=1", impact::kExitBadScene, "[foam] nope: unknown key"},
      {scene_file + " --out /dev/null/caseSettings", impact::kExitFailed, "cannot write"},
  };
  for (const Case& c : cases) {
    const auto [rc, out] = run(bin + c.args);
    EXPECT_EQ(rc, c.code) << c.args << "\n" << out;
    EXPECT_EQ(out.rfind("foam-settings: ", 0), 0u) << c.args << "\n" << out;
    EXPECT_NE(out.find(c.message), std::string::npos) << c.args << "\n" << out;
  }
}

TEST(FoamSettings, MeshMustFitTheLayer) {
  scene::Scene s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml");
  s.foam.cell = 0.03;  // 4 m / 0.03 m is not whole
  scene::validate(s);
  EXPECT_THROW((void)case_settings(s), scene::SceneError);
}

}  // namespace

/// \file test_scene.cpp
/// \brief The scene file: the paper's scenes parse to the paper's numbers;
///        each kind of bad input gives an error naming file, key and range.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "impact/scene/scene.hpp"

using impact::scene::SceneError;

namespace {

const std::string kMinimal = R"(
[geometry]
h0 = 0.5
v0 = 10.0
L = 4.0
[fluid]
rho0 = 1000.0
c0 = 1400.0
[run]
end_time = 1e-3
[probes]
heights = [0.01, 0.25]
)";

std::string error_of(const std::string& text) {
  try {
    (void)impact::scene::parse(text, "bad.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(Scene, PaperScenesParse) {
  for (const char* c : {"1400", "700"}) {
    const auto s = impact::scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c" + c + ".toml");
    EXPECT_EQ(s.name, std::string("impact-c") + c);
    EXPECT_DOUBLE_EQ(s.geometry.h0, 0.5);
    EXPECT_DOUBLE_EQ(s.geometry.v0, 10.);
    EXPECT_DOUBLE_EQ(s.geometry.L, 4.);
    EXPECT_DOUBLE_EQ(s.fluid.c0, std::stod(c));
    EXPECT_DOUBLE_EQ(s.p_J(), 1000. * std::stod(c) * 10.);
    EXPECT_DOUBLE_EQ(s.h(), 1.3 * 0.005);
    // The paper's particle count: about 79,000 at d0 = 0.005.
    EXPECT_EQ(s.fluid_nx() * s.fluid_ny(), 80000);
    // 2h = 2.6 d0 needs three layers of boundary particles.
    EXPECT_EQ(s.boundary_layers(), 3);
    EXPECT_NEAR(s.sph.lj_D, 5. * 9.81 * 0.5, 1e-9);
    EXPECT_FALSE(s.probes.heights.empty());
    EXPECT_LE(s.probes.interval, 1e-5);
  }
}

TEST(Scene, DefaultsAndDerived) {
  const auto s = impact::scene::parse(kMinimal, "min.toml");
  EXPECT_EQ(s.sph.boundary, impact::scene::Boundary::adami);
  EXPECT_FALSE(s.physics.gravity);  // only what the scene asks for
  EXPECT_NEAR(s.acoustic_time(), 0.5 / 1400., 1e-15);
  EXPECT_NEAR(s.froude(), 10. / std::sqrt(9.81 * 0.5), 1e-12);
  EXPECT_NEAR(s.foam_dt(), 0.3 * 0.01 / 1400., 1e-15);
  // The water fills the bed, whose back end is open.
  EXPECT_DOUBLE_EQ(s.geometry.water_length(), 4.);
  EXPECT_EQ(s.geometry.back, impact::scene::BackEnd::open);
}

TEST(Scene, DamBreakTank) {
  // A water column at rest against a back wall, the bed ahead of it dry.
  std::string t = replace(kMinimal, "v0 = 10.0\nL = 4.0", "v0 = 0.0\nL = 1.6\ncolumn = 0.6\nback = \"wall\"");
  t = replace(t, "[run]", "[physics]\ncompressible = false\ngravity = true\n[sph]\nd0 = 0.01\n[run]");
  const auto s = impact::scene::parse(t, "tank.toml");
  EXPECT_DOUBLE_EQ(s.geometry.water_length(), 0.6);
  EXPECT_EQ(s.geometry.back, impact::scene::BackEnd::wall);
  EXPECT_EQ(s.fluid_nx(), 60);  // the column, not the bed
  EXPECT_EQ(s.fluid_ny(), 50);
  // Fluid, the bed (0 <= x <= L), two walls with their corners, 3 layers each.
  const std::size_t nl = 3, wall = 100;  // height 2 h0 = 1 m
  EXPECT_EQ(s.sph_particle_count(), 60u * 50u + nl * 160u + 2u * (nl * nl + nl * wall));
}

TEST(Scene, UnknownKeyIsNamed) {
  const auto e = error_of(replace(kMinimal, "c0 = 1400.0", "c0 = 1400.0\nsound = 3"));
  EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("[fluid] sound"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(Scene, UnknownTableIsNamed) {
  const auto e = error_of(kMinimal + "[solver]\nx = 1\n");
  EXPECT_NE(e.find("[solver]"), std::string::npos) << e;
}

TEST(Scene, MissingKeyIsNamed) {
  const auto e = error_of(replace(kMinimal, "v0 = 10.0\n", ""));
  EXPECT_NE(e.find("[geometry] v0"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST(Scene, OutOfRangeNamesValueAndRange) {
  const auto e = error_of(replace(kMinimal, "h0 = 0.5", "h0 = -0.5"));
  EXPECT_NE(e.find("[geometry] h0 = -0.5"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed"), std::string::npos) << e;
  const auto e2 = error_of(kMinimal + "[sph]\ncfl = 2.5\n");
  EXPECT_NE(e2.find("[sph] cfl = 2.5: out of range"), std::string::npos) << e2;
  const auto e3 = error_of(replace(kMinimal, "c0 = 1400.0", "c0 = 19.0"));
  EXPECT_NE(e3.find("[fluid] c0 = 19: must be at least 2 v0"), std::string::npos) << e3;  // near-sonic impact
}

TEST(Scene, WrongTypeIsNamed) {
  const auto e = error_of(replace(kMinimal, "L = 4.0", "L = \"four\""));
  EXPECT_NE(e.find("[geometry] L"), std::string::npos) << e;
  EXPECT_NE(e.find("number"), std::string::npos) << e;
  const auto e2 = error_of(kMinimal + "[sph]\nboundary = \"mirror\"\n");
  EXPECT_NE(e2.find("[sph] boundary"), std::string::npos) << e2;
  EXPECT_NE(e2.find("\"paper\""), std::string::npos) << e2;
}

TEST(Scene, LatticeMustFit) {
  const auto e = error_of(kMinimal + "[sph]\nd0 = 0.003\n");
  EXPECT_NE(e.find("whole multiple"), std::string::npos) << e;
}

TEST(Scene, SyntaxErrorHasLine) {
  const auto e = error_of("[geometry]\nh0 = = 1\n");
  EXPECT_NE(e.find("bad.toml:2"), std::string::npos) << e;
}

TEST(Scene, MissingFile) {
  try {
    (void)impact::scene::load("/nonexistent/scene.toml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.toml"), std::string::npos);
  }
}

TEST(Scene, ProbesAndTimesChecked) {
  EXPECT_NE(error_of(replace(kMinimal, "heights = [0.01, 0.25]", "heights = []")).find("[probes] heights"),
            std::string::npos);
  // The case chooses its OpenFOAM application itself: no scene key selects it.
  EXPECT_NE(error_of(kMinimal + "[foam]\nsolver = \"interFoam\"\n").find("[foam] solver: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(kMinimal + "[foam]\nwall_ramp_cells = -1\n").find("[foam] wall_ramp_cells = -1"),
            std::string::npos);
  EXPECT_NE(error_of(kMinimal + "[foam]\nwall_ramp_cells = 1.5\n").find("[foam] wall_ramp_cells"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kMinimal, "end_time = 1e-3", "end_time = 1e-3\nsnapshot_times = [2e-3]"))
                .find("[run] snapshot_times"),
            std::string::npos);
}

TEST(Scene, OverridesApplyAndAreRecorded) {
  const std::string t = impact::scene::apply_overrides(kMinimal, "min.toml",
                                                       {"sph.d0=0.01", "sph.boundary=\"paper\""});
  const auto s = impact::scene::parse(t, "min.toml");
  EXPECT_DOUBLE_EQ(s.sph.d0, 0.01);
  EXPECT_EQ(s.sph.boundary, impact::scene::Boundary::paper);
  EXPECT_NE(s.text.find("overrides"), std::string::npos);
  EXPECT_THROW((void)impact::scene::apply_overrides(kMinimal, "min.toml", {"d0=1"}), SceneError);
}

// The file as written is checked before any override: an override that
// replaces a bad value does not make the file pass; an override's own error
// says it came from the overrides.
TEST(Scene, FileIsValidatedBeforeOverrides) {
  const auto path = std::filesystem::temp_directory_path() / "impact-scene-zero-d0.toml";
  {
    std::ofstream f(path);
    f << replace(kMinimal, "[probes]", "[sph]\nd0 = 0.0\n[probes]");
  }
  try {
    (void)impact::scene::load(path, {"sph.d0=0.01"});
    ADD_FAILURE() << "a file with d0 = 0 was accepted through an override";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("impact-scene-zero-d0.toml: [sph] d0 = 0"), std::string::npos) << m;
    EXPECT_EQ(m.find("with --set"), std::string::npos) << m;
  }
  {
    std::ofstream f(path);
    f << kMinimal;
  }
  try {
    (void)impact::scene::load(path, {"sph.d0=-1"});
    ADD_FAILURE() << "a bad override was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("(with --set overrides): [sph] d0 = -1"), std::string::npos) << e.what();
  }
  const auto ok = impact::scene::load(path, {"sph.d0=0.01"});
  EXPECT_EQ(ok.sph.d0, 0.01);
  EXPECT_EQ(ok.source, path.string());
  std::filesystem::remove(path);
}

TEST(Scene, ChecksTableIsValidated) {
  const auto ok = impact::scene::parse(kMinimal + "[checks]\ndensity_max = 1.1\nescape = \"remove\"\n", "ok.toml");
  EXPECT_EQ(ok.checks.density_max, 1.1);
  EXPECT_EQ(ok.checks.escape, impact::scene::Escape::remove);
  EXPECT_NE(error_of(kMinimal + "[checks]\nescape = \"drop\"\n").find("[checks] escape"), std::string::npos);
  EXPECT_NE(error_of(kMinimal + "[checks]\ndensity_min = 1.5\n").find("[checks] density_min = 1.5: out of range"),
            std::string::npos);
  EXPECT_NE(error_of(kMinimal + "[checks]\npair_min = -1\n").find("[checks] pair_min = -1: out of range"),
            std::string::npos);
  EXPECT_NE(error_of(kMinimal + "[checks]\nfoo = 1\n").find("[checks] foo: unknown key"), std::string::npos);
  const auto foam = impact::scene::parse(kMinimal + "[checks]\ncourant_max = 0.5\npressure_max = 2.5\n", "ok.toml");
  EXPECT_EQ(foam.checks.courant_max, 0.5);
  EXPECT_EQ(foam.checks.pressure_max, 2.5);
  EXPECT_NE(error_of(kMinimal + "[checks]\ncourant_max = 0\n").find("[checks] courant_max = 0: out of range"),
            std::string::npos);
}

TEST(Scene, ExperimentOfADamBreak) {
  using impact::scene::ExperimentName;
  // Absent: none; in the shipped dam breaks, the experiment each names.
  EXPECT_EQ(impact::scene::parse(kMinimal, "ok.toml").experiment.name, ExperimentName::none);
  const std::string dir = std::string(IMPACT_SOURCE_DIR) + "/scenes/";
  const auto mm = impact::scene::load(dir + "dambreak-martin-moyce.toml");
  EXPECT_EQ(mm.experiment.name, ExperimentName::martin_moyce);
  EXPECT_TRUE(mm.geometry.tank());
  EXPECT_NEAR(mm.geometry.h0 / mm.geometry.water_length(), 2., 1e-12);  // n^2 = 2
  EXPECT_NEAR(mm.geometry.water_length() / mm.sph.d0, 40., 1e-9);
  EXPECT_NEAR(mm.geometry.water_length() / mm.foam.cell, 40., 1e-9);
  const auto lo = impact::scene::load(dir + "dambreak-lobovsky.toml");
  EXPECT_EQ(lo.experiment.name, ExperimentName::lobovsky);
  EXPECT_EQ(lo.probes.heights, (std::vector<double>{0.003, 0.015, 0.03, 0.08}));
  EXPECT_STREQ(impact::scene::to_string(ExperimentName::martin_moyce), "martin-moyce");
}

// A scene built in code is held to the same combination as a file: the
// reconstruction without a Riemann term selects nothing (and the solver has
// no pair pass for it).
TEST(Scene, ReconstructionNeedsARiemannTerm) {
  auto s = impact::scene::parse(kMinimal, "code.toml");
  s.sph.riemann_reconstruction = true;
  s.sph.front = impact::scene::Front::none;
  s.sph.riemann_continuity = false;
  try {
    impact::scene::validate(s);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("[sph] riemann_reconstruction: selects nothing"), std::string::npos)
        << e.what();
  }
  s.sph.riemann_continuity = true;
  EXPECT_NO_THROW(impact::scene::validate(s));
}

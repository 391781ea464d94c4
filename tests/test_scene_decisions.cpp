/// \file test_scene_decisions.cpp
/// \brief What follows from a scene for every room: the regime of each
///        shipped scene, the repeated run, the OpenFOAM case's refusals,
///        and a tank's quick spacing against a brute-force search.
#include "impact/scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace impact::scene;

namespace {

Scene shipped(const std::string& name, const std::vector<std::string>& sets = {}) {
  return load(std::string(IMPACT_SOURCE_DIR) + "/scenes/" + name + ".toml", sets);
}

/// The value of "key=value" among overrides, as a number.
double value_of(const std::vector<std::string>& sets, const std::string& key) {
  for (const auto& s : sets)
    if (s.rfind(key + "=", 0) == 0) return std::stod(s.substr(key.size() + 1));
  ADD_FAILURE() << "no override of " << key;
  return NAN;
}

bool divides(double d, double length) {
  const double n = length / d;
  return std::abs(n - std::round(n)) < 1e-6;
}

}  // namespace

TEST(SceneDecisions, RegimeOfEachShippedScene) {
  EXPECT_EQ(shipped("impact-c1400").regime(), Regime::acoustic);
  EXPECT_EQ(shipped("impact-c700").regime(), Regime::acoustic);
  EXPECT_EQ(shipped("long-fr0.1").regime(), Regime::long_term);
  EXPECT_EQ(shipped("long-fr2.86").regime(), Regime::long_term);
  EXPECT_EQ(shipped("dambreak-lobovsky").regime(), Regime::tank);
  EXPECT_EQ(shipped("dambreak-martin-moyce").regime(), Regime::tank);
  EXPECT_STREQ(to_string(Regime::tank), "dam break");
}

TEST(SceneDecisions, OnlyAnAcousticRunToTheShortTermIsRepeated) {
  const Scene s = shipped("impact-c1400");
  EXPECT_TRUE(s.reaches_short_term());
  EXPECT_EQ(s.repro_override(), "geometry.v0=10.1");
  EXPECT_FALSE(shipped("impact-c1400", {"run.end_time=0.001", "run.snapshot_times=[0.0005]"}).reaches_short_term());
  EXPECT_FALSE(shipped("long-fr2.86").reaches_short_term());  // 2 s long, but incompressible
}

TEST(SceneDecisions, ShippedScenesReachOpenFoam) {
  for (const char* n : {"impact-c1400", "impact-c700", "long-fr0.1", "long-fr2.86", "dambreak-lobovsky",
                        "dambreak-martin-moyce"})
    EXPECT_EQ(shipped(n).foam_refusal(), "") << n;
}

TEST(SceneDecisions, OpenFoamRefusalsNameTheKey) {
  Scene s = shipped("impact-c1400");
  s.physics.inflow = true;  // compressibleInterFoam has no inlet
  EXPECT_NE(s.foam_refusal().find("[physics] inflow"), std::string::npos) << s.foam_refusal();
  s = shipped("impact-c1400");
  s.geometry.back = BackEnd::wall;  // nor a closed back end
  EXPECT_NE(s.foam_refusal().find("[geometry] back"), std::string::npos) << s.foam_refusal();
  s = shipped("long-fr0.1");
  s.physics.inflow = false;  // interFoam without inflow and open: no case
  EXPECT_NE(s.foam_refusal().find("[physics] compressible = false"), std::string::npos) << s.foam_refusal();
  s = shipped("impact-c1400");
  s.foam.cell = 0.03;  // L = 4 m is not a whole number of cells
  EXPECT_NE(s.foam_refusal().find("[geometry] L"), std::string::npos) << s.foam_refusal();
  s.foam.cell = 0.02;
  s.geometry.height = 1.01;  // the compressible case's air layer is square cells
  EXPECT_NE(s.foam_refusal().find("[geometry] height - h0"), std::string::npos) << s.foam_refusal();
}

// The quick spacing of a tank: the largest d that divides L, h0 and the
// column and is at most a tenth of the column's width and height, found
// here by trying L / n for n = 1, 2, ...
TEST(SceneDecisions, TankQuickSpacingIsTheCoarsestThatFits) {
  for (const char* n : {"dambreak-lobovsky", "dambreak-martin-moyce"}) {
    const Scene s = shipped(n);
    const auto q = s.quick_overrides();
    const double d = value_of(q, "sph.d0");
    EXPECT_EQ(value_of(q, "foam.cell"), d);
    EXPECT_DOUBLE_EQ(value_of(q, "run.end_time"), s.run.end_time / 2.);
    const auto& G = s.geometry;
    const double most = std::min(G.h0, G.water_length()) / 10.;
    double brute = NAN;
    for (int k = 1; k < 100000; ++k) {
      const double c = G.L / k;
      if (c <= most * (1. + 1e-9) && divides(c, G.h0) && divides(c, G.water_length())) {
        brute = c;
        break;
      }
    }
    EXPECT_NEAR(d, brute, 1e-9 * brute) << n;
    // and the quick scene loads: the lattice fits
    EXPECT_NO_THROW((void)shipped(n, q)) << n;
  }
}

TEST(SceneDecisions, QuickRunsOfTheOtherRegimes) {
  const auto a = shipped("impact-c1400").quick_overrides();
  EXPECT_EQ(value_of(a, "sph.d0"), 0.02);
  EXPECT_EQ(value_of(a, "foam.cell"), 0.025);
  const auto l = shipped("long-fr2.86").quick_overrides();
  EXPECT_EQ(value_of(l, "run.end_time"), 0.5);
  EXPECT_NO_THROW((void)shipped("impact-c1400", a));
  EXPECT_NO_THROW((void)shipped("long-fr2.86", l));
}

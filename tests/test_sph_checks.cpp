/// \file test_sph_checks.cpp
/// \brief Each check of an SPH run fires on a state built to trigger it,
///        names the check, the step, the particle and its position, and
///        leaves the run file readable and marked incomplete with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <unistd.h>

#include "impact/compare/record.hpp"
#include "impact/h5/h5.hpp"
#include "impact/h5/run_file.hpp"
#include "impact/scene/scene.hpp"
#include "impact/sph/checks.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/run.hpp"
#include "impact/sph/solver.hpp"
#include "temp_dir.hpp"

using namespace impact;
using namespace impact::sph;

namespace {

using impact::test::temp_dir;

/// Runs the coarse paper scene with `set` and returns the run error's text,
/// checking that the run file says the same and is marked incomplete.
/// Without particle shifting, which evens out the corner of the impact front
/// where the step first shrinks.
std::string failed_run(const std::string& name, const std::vector<std::string>& set) {
  std::vector<std::string> o = {"sph.d0=0.02", "run.end_time=2e-4", "run.snapshot_times=[]", "physics.shifting=false"};
  o.insert(o.end(), set.begin(), set.end());
  const auto s = scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml", o, name);
  const auto dir = temp_dir(name);
  RunOptions opt;
  opt.out_dir = dir;
  opt.progress = false;
  std::string msg;
  try {
    (void)run(s, opt);
    ADD_FAILURE() << name << ": the run did not stop";
  } catch (const RunError& e) {
    msg = e.what();
  }
  const auto file = dir / (name + ".h5");
  {
    const h5::File f = h5::File::open_read(file);
    namespace a = h5::run_file::attr;
    EXPECT_EQ(h5::read_attr_int(f.id(), a::complete), 0);
    const std::string status = h5::read_attr_string(f.id(), a::status);
    EXPECT_EQ(status.rfind("failed: ", 0), 0u) << status;
    EXPECT_NE(msg.find(status.substr(8)), std::string::npos) << "run error and run file disagree";
    EXPECT_GT(h5::read(f.id(), "series/t").size(), 0u) << "what was done is kept";
  }
  EXPECT_THROW((void)compare::read_sph(file), compare::ReadError);
  std::filesystem::remove_all(dir);
  // Every stop names the step, the ST, the particle and its position.
  EXPECT_NE(msg.find("step "), std::string::npos) << msg;
  EXPECT_NE(msg.find(", ST "), std::string::npos) << msg;
  EXPECT_NE(msg.find(": particle "), std::string::npos) << msg;
  EXPECT_NE(msg.find(") m: "), std::string::npos) << msg;
  return msg;
}

}  // namespace

// The impact compresses the water by p_J / (rho0 c0^2) = 0.7 %: a band that
// allows 0.1 % stops the run at the wall.
TEST(Checks, DensityOutsideTheBandStopsTheRun) {
  const auto m = failed_run("band", {"checks.density_max=1.001"});
  EXPECT_NE(m.find("outside [0.8, 1.001] rho0"), std::string::npos) << m;
}

// The impact shortens the step below the estimate made with |v| = v0: the
// front's divergence (zeta, eq. 8) sets it at 0.991 of the estimate from the
// first step (and no lower than 0.990 later), so a floor at 0.995 stops the run.
TEST(Checks, TimeStepBelowTheFloorStopsTheRun) {
  const auto m = failed_run("dt", {"checks.dt_min=0.995"});
  EXPECT_NE(m.find("[checks] dt_min"), std::string::npos) << m;
}

// The lattice starts at exactly d0; compression brings neighbours closer.
TEST(Checks, ClumpingStopsTheRun) {
  const auto m = failed_run("pair", {"checks.pair_min=0.999"});
  EXPECT_NE(m.find("clumping"), std::string::npos) << m;
}

TEST(Checks, NonFiniteStateIsNamed) {
  Particles P;
  const Tait eos(1000., 100., 7.);
  add_fluid_block(P, 0., 0.1, 0., 0.1, 0.01, 0., 0., eos, [](double) { return 0.; });
  scene::Checks c;
  EXPECT_FALSE(check_state(P, c, 1000., 0.01, nullptr, nullptr, 1));
  P.v[37] = std::numeric_limits<double>::quiet_NaN();
  const auto v = check_state(P, c, 1000., 0.01, nullptr, nullptr, 2);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->index, 37u);
  EXPECT_NE(v->what.find("non-finite"), std::string::npos) << v->what;
}

namespace {
/// A still block and one particle flying up out of the domain box
/// (y1 = 2 height = 2 m for the default geometry).
Particles block_and_flyer() {
  Particles P;
  const Tait eos(1000., 100., 7.);
  add_fluid_block(P, 0., 0.1, 0., 0.1, 0.01, 0., 0., eos, [](double) { return 0.; });
  P.add(Kind::fluid, 0.05, 1.97, 0., 50., 1000., 0.1);
  return P;
}
}  // namespace

TEST(Checks, LeavingTheDomainStopsTheRun) {
  scene::Scene s;
  s.source = "test_sph_checks.cpp";
  s.probes.heights = {0.};  // a scene the solver validates
  s.sph.d0 = 0.01;
  s.fluid.c0 = 100.;
  s.sph.threads = 1;
  Solver S(s, block_and_flyer());
  try {
    for (int k = 0; k < 200; ++k) S.step(1.);
    ADD_FAILURE() << "the particle left the box and the run went on";
  } catch (const Blowup& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("left the domain box"), std::string::npos) << m;
    EXPECT_NE(m.find("particle 100 at (0.05, 2.0"), std::string::npos) << m;
  }
}

TEST(Checks, LeavingTheDomainRemovesAndCountsWhenAsked) {
  scene::Scene s;
  s.source = "test_sph_checks.cpp";
  s.probes.heights = {0.};  // a scene the solver validates
  s.sph.d0 = 0.01;
  s.fluid.c0 = 100.;
  s.sph.threads = 1;
  s.checks.escape = scene::Escape::remove;
  Solver S(s, block_and_flyer());
  for (int k = 0; k < 200; ++k) S.step(1.);
  EXPECT_EQ(S.removed(), 1);
  EXPECT_EQ(S.particles().count_fluid(), 100u);
  for (std::size_t i = 0; i < S.particles().size(); ++i) EXPECT_NE(S.particles().id[i], 100u);
}

TEST(Checks, ASceneBuiltInCodeIsValidatedByTheSolver) {
  // No scene reaches the solver unchecked: one built field by field with a
  // spacing no file may give is refused with the key named, as load refuses it.
  scene::Scene s;
  s.source = "a scene built in code";
  s.probes.heights = {0.};
  s.sph.d0 = -0.01;
  try {
    Solver S(s, block_and_flyer());
    ADD_FAILURE() << "the solver took a negative d0";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("a scene built in code: [sph] d0"), std::string::npos) << e.what();
  }
}

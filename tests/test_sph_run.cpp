/// \file test_sph_run.cpp
/// \brief The SPH run as a whole: an interrupted run's file stays readable
///        and marked incomplete, the inflow keeps a uniform stream uniform
///        and brings its mass, and the run-up's two definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <csignal>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "impact/h5/h5.hpp"

#include "impact/compare/record.hpp"
#include "impact/compare/reference.hpp"
#include "impact/scene/scene.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/observables.hpp"
#include "impact/sph/run.hpp"
#include "impact/sph/solver.hpp"
#include "temp_dir.hpp"

using namespace impact;
using namespace impact::sph;


namespace {
using impact::test::temp_dir;
}  // namespace

// An interrupted run (killed mid-way) leaves a readable file with what it
// finished, marked incomplete, which the reader refuses as a result.
TEST(RunFile, InterruptedRunIsReadableAndMarkedIncomplete) {
  const auto dir = temp_dir("killed");
  const std::string scene = std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml";
  const std::string out = dir.string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(IMPACT_SPH_BIN, IMPACT_SPH_BIN, "run", scene.c_str(), "--out", out.c_str(), "--quiet",
          "--set", "sph.d0=0.01", "--set", "sph.threads=1", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto file = dir / "impact-c1400.h5";
  // Wait until some samples are on disk, then kill it hard.
  for (int k = 0; k < 200; ++k) {
    usleep(50000);
    if (std::filesystem::exists(file) && std::filesystem::file_size(file) > 200000) break;
  }
  usleep(300000);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be interrupted";
  const h5::File f = h5::File::open_read(file);
  EXPECT_EQ(h5::read_attr_int(f.id(), "complete"), 0);
  EXPECT_EQ(h5::read_attr_string(f.id(), "status"), "running");
  const auto t = h5::read(f.id(), "series/t");
  EXPECT_GT(t.size(), 2u);
  std::vector<hsize_t> dims;
  const auto pp = h5::read(f.id(), "series/probe_p", &dims);
  EXPECT_EQ(dims.at(0), t.size());
  EXPECT_THROW((void)compare::read_sph(file), compare::ReadError);
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------
// The inflow buffer feeding a channel: the stream near the inlet stays the
// uniform (h0, v0) layer it is fed as (no pressure shock at the buffer's
// edge), and the mass brought in is rho h0 v0 t to within one column.
TEST(Inflow, UniformStreamStaysUniformAndBringsItsMass) {
  scene::Scene c;
  c.source = "test_sph_run.cpp";
  c.probes.heights = {0.};  // a scene the solver validates
  c.geometry.h0 = 0.1;
  c.geometry.v0 = 0.2;
  c.geometry.L = 1.2;  // the wall's reflection reaches x = 0.3 m only after the window
  c.geometry.height = 0.3;
  c.sph.d0 = 0.01;
  c.fluid.c0 = 20.;  // artificial: 20 sqrt(g h0)
  c.physics.gravity = true;
  c.physics.density_diffusion = true;
  c.sph.diffusion_hydrostatic = true;
  c.physics.viscosity = true;
  c.physics.lennard_jones = true;
  c.sph.lj_D = 5. * c.fluid.g * c.geometry.h0;
  c.sph.front = scene::Front::riemann;
  c.sph.riemann_eta = 1000.;
  c.physics.inflow = true;
  c.physics.compressible = false;
  c.run.end_time = 0.5;
  c.probes.heights = {0.01};
  scene::validate(c);
  const double rho0 = c.fluid.rho0, g = c.fluid.g, h0 = c.geometry.h0, v0 = c.geometry.v0, d0 = c.sph.d0;

  Solver S(c, build_impact(c));
  double mass0 = 0.;
  for (std::size_t i = 0; i < S.particles().size(); ++i)
    if (S.particles().kind[i] == Kind::fluid) mass0 += S.particles().mass[i];
  const std::size_t n0 = S.particles().size();
  // The wall's impact (rho0 c0 v0 = 4 rho0 g h0 at this sound speed) rings
  // through the channel acoustically; the layer's state is judged on its
  // time means over 0.1-0.5 s, sampled every 0.01 s.
  const double ys[] = {0.02, 0.05, 0.08};
  double depth = 0., u = 0., p[3] = {0., 0., 0.};
  int n = 0;
  for (double t = 0.1; t <= 0.5 + 1e-9; t += 0.01, ++n) {
    while (S.time() < t - 1e-12) S.step(t);
    const Particles& P = S.particles();
    depth += depth_at(P, 0.2, 2. * d0);
    double mu = 0., m = 0.;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::fluid && P.x[i] > 0.05 && P.x[i] < 0.35) {
        mu += P.mass[i] * P.u[i];
        m += P.mass[i];
      }
    u += mu / m;
    for (int k = 0; k < 3; ++k) p[k] += probe(P, S.cells(), S.kernel(), 0.1, ys[k]).p;
  }
  EXPECT_NEAR(depth / n, h0, 0.02 * h0) << "mean depth at x = 0.2 m";
  EXPECT_NEAR(u / n, v0, 0.03 * v0) << "mean velocity of 0.05 < x < 0.35 m";
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(p[k] / n, rho0 * g * (h0 - ys[k]), 0.05 * rho0 * g * h0) << "mean pressure at (0.1, " << ys[k] << ") m";

  double mass = 0.;
  for (std::size_t i = 0; i < S.particles().size(); ++i)
    if (S.particles().kind[i] == Kind::fluid) mass += S.particles().mass[i];
  const double column = rho0 * h0 * d0;
  EXPECT_NEAR(mass - mass0, rho0 * h0 * v0 * S.time(), column);
  EXPECT_NEAR(S.inflow().mass, mass - mass0, 1e-9 * mass);
  // One new buffer particle for each that entered: the buffer keeps its size.
  EXPECT_EQ(S.particles().size(), n0 + static_cast<std::size_t>(S.inflow().particles));
}

// The run-up two spacings thick ignores a film one particle thick on the
// wall and spray in the next band alone; the highest wet point does not.
TEST(Observables, RunupTwoThickIgnoresAFilmOneParticleThick) {
  const double d0 = 0.01, L = 1.0, rho0 = 1000.;
  Particles P;
  auto fluid = [&](double x, double y) { P.add(Kind::fluid, x, y, 0., 0., rho0, rho0 * d0 * d0); };
  for (int i = 0; i < 100; ++i)  // a layer 0.30 m deep over the whole length
    for (int j = 0; j < 30; ++j) fluid((i + 0.5) * d0, (j + 0.5) * d0);
  for (int j = 30; j < 60; ++j) fluid(L - 0.5 * d0, (j + 0.5) * d0);    // a film on the wall to 0.60 m
  for (int j = 70; j < 75; ++j) fluid(L - 1.5 * d0, (j + 0.5) * d0);    // spray in the next band alone
  P.add(Kind::wall, L + 0.5 * d0, 0.905, 0., 0., rho0, rho0 * d0 * d0);  // the wall is not water
  EXPECT_NEAR(runup(P, L, d0), 0.60, 1e-12);
  std::vector<std::uint8_t> rows;
  EXPECT_NEAR(runup_thick(P, L, d0, rows), 0.30, 1e-12);
  // the film thickened to two particles to 0.45 m: the thick run-up follows it
  for (int j = 30; j < 45; ++j) fluid(L - 1.5 * d0, (j + 0.5) * d0);
  EXPECT_NEAR(runup_thick(P, L, d0, rows), 0.45, 1e-12);
  // a dry wall
  Particles dry;
  dry.add(Kind::fluid, 0.5, 0.005, 0., 0., rho0, rho0 * d0 * d0);
  EXPECT_EQ(runup_thick(dry, L, d0, rows), 0.);
}

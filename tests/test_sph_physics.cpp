/// \file test_sph_physics.cpp
/// \brief The SPH solver against physics: momentum conservation, the
///        hydrostatic tank, the 1D water hammer (Joukowsky), and the paper's
///        scene at coarse resolution.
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

scene::Scene paper_scene(const std::vector<std::string>& overrides) {
  return scene::load(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml", overrides);
}

const char* name_of(scene::Boundary b) { return scene::to_string(b); }

}  // namespace

// ---------------------------------------------------------------------------
// An isolated patch with random velocities and densities, every term on:
// the symmetric pair forces conserve total momentum to round-off.
TEST(Conservation, IsolatedPatchKeepsMomentum) {
  scene::Scene c;
  c.source = "test_sph_physics.cpp";
  c.probes.heights = {0.};  // a scene the solver validates
  c.sph.d0 = 0.01;
  c.fluid.c0 = 50.;
  c.physics.density_diffusion = true;
  c.physics.viscosity = true;
  c.fluid.nu = 1e-4;
  c.sph.front = scene::Front::riemann;
  const Tait eos(c.fluid.rho0, c.fluid.c0, c.fluid.gamma);
  Particles P;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> du(-1., 1.), dx(-0.1, 0.1);
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j) {
      const double rho = eos.density(2e3 * du(rng));
      P.add(Kind::fluid, (i + 0.5 + dx(rng)) * c.sph.d0, (j + 0.5 + dx(rng)) * c.sph.d0, du(rng),
            du(rng), rho, rho * c.sph.d0 * c.sph.d0);
    }
  Solver S(c, P);
  const Vec2 m0 = momentum(S.particles());
  double scale = 0.;
  for (std::size_t i = 0; i < S.particles().size(); ++i) {
    scale += S.particles().mass[i] * std::hypot(S.particles().u[i], S.particles().v[i]);
  }
  for (int k = 0; k < 100; ++k) S.step(1.);
  const Vec2 m1 = momentum(S.particles());
  EXPECT_GT(S.steps(), 99);
  EXPECT_LT((m1 - m0).norm() / scale, 1e-13) << "dP = " << (m1 - m0).transpose();
  // The patch did evolve (the test is not vacuous).
  double moved = 0.;
  for (std::size_t i = 0; i < S.particles().size(); ++i) moved += std::abs(S.particles().p[i]);
  EXPECT_GT(moved, 0.);
}

// ---------------------------------------------------------------------------
// Hydrostatic tank at rest, low c0: over 0.2-0.45 s the bed pressure is rho g H
// and no particle has left.
class HydrostaticTank : public ::testing::TestWithParam<scene::Boundary> {};

TEST_P(HydrostaticTank, BedPressureOverAQuarterSecond) {
  const double H = 0.4, Wd = 0.4, d0 = 0.01, g = 9.81, rho0 = 1000.;
  scene::Scene c;
  c.source = "test_sph_physics.cpp";
  c.probes.heights = {0.};  // a scene the solver validates
  c.sph.d0 = d0;
  c.fluid.c0 = 28.;  // 14 sqrt(g H)
  c.fluid.g = g;
  c.physics.gravity = true;
  c.physics.density_diffusion = true;
  c.sph.diffusion_hydrostatic = true;  // the plain Molteni-Colagrossi term drifts at rest (Antuono et al. 2012)
  c.physics.viscosity = true;
  c.physics.lennard_jones = true;
  c.sph.lj_D = 5. * g * H;
  c.sph.boundary = GetParam();
  // The still tank pairs particles later on (no particle shifting yet): with
  // the hydrostatic diffusion term two fluid particles on the tank's centre
  // line (x = 0.2 m, y = 0.194 m) close to 0.049 d0 at 0.495 s (Adami wall:
  // the clumping guard stops the run), and with the paper's boundary their
  // closing speed drives the time step below 1e-3 of the estimate at
  // 0.494 s (the time-step guard stops it). The plain term, and the old sign
  // of the correction (which doubled the hydrostatic difference), diffused
  // that mode away. The window ends before it, at 0.45 s.
  const Tait eos(rho0, c.fluid.c0, c.fluid.gamma);
  auto hydro = [&](double y) { return y < H ? rho0 * g * (H - y) : 0.; };
  const double t = 3 * d0;
  Particles P;
  add_fluid_block(P, 0., Wd, 0., H, d0, 0., 0., eos, hydro);
  add_boundary_block(P, Kind::bed, 0., Wd, -t, 0., d0, rho0, 0., 1., eos, hydro);
  add_boundary_block(P, Kind::wall, -t, 0., -t, 0., d0, rho0, 0., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, Wd, Wd + t, -t, 0., d0, rho0, 0., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, -t, 0., 0., 1.5 * H, d0, rho0, 1., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, Wd, Wd + t, 0., 1.5 * H, d0, rho0, -1., 0., eos, hydro);
  Solver S(c, P);
  // Bed pressure: the deepest row (y < d0) across the middle half of the tank,
  // averaged over 0.2-0.45 s: the column, started from the exact hydrostatic
  // state rather than the discrete one, rings at its acoustic period 4 H / c0
  // (0.057 s) with almost no damping (nu = 1e-6).
  double sum = 0., mid = 0., bed_layer = 0.;
  int n = 0, nmid = 0, nbed = 0;
  for (int k = 0; k <= 100; ++k) {
    const double ts = 0.2 + 0.0025 * k;
    while (S.time() < ts) S.step(ts);
    mid += probe(S.particles(), S.cells(), S.kernel(), 0.5 * Wd, 0.5 * H).p;
    ++nmid;
    const auto& Q = S.particles();
    for (std::size_t i = 0; i < Q.size(); ++i) {
      if (Q.x[i] < 0.25 * Wd || Q.x[i] > 0.75 * Wd) continue;
      if (Q.kind[i] == Kind::fluid && Q.y[i] < d0) {
        sum += Q.p[i];
        ++n;
      }
      if (Q.kind[i] == Kind::bed && Q.y[i] > -d0) {
        bed_layer += Q.p[i];
        ++nbed;
      }
    }
  }
  const auto& Q = S.particles();
  for (std::size_t i = 0; i < Q.size(); ++i) {
    if (Q.kind[i] != Kind::fluid) continue;
    EXPECT_GT(Q.x[i], 0.) << "left the tank";
    EXPECT_LT(Q.x[i], Wd) << "left the tank";
    EXPECT_GT(Q.y[i], 0.) << "through the bed";
    EXPECT_LT(Q.y[i], 1.1 * H) << "jumped";
  }
  ASSERT_GT(n, 100);
  const double pbed = sum / n;
  const double rgh = rho0 * g * H;
  // The pressure the bed's first particle layer (y = -d0/2) carries.
  std::printf("%s: fluid row %.4f, bed layer %.4f of the hydrostatic value\n", name_of(GetParam()),
              pbed / (rho0 * g * (H - 0.5 * d0)), bed_layer / nbed / (rho0 * g * (H + 0.5 * d0)));
  // Both boundaries hold the bed: with the diffusion's hydrostatic part taken
  // off as it should be, the paper's boundary particles keep their density
  // too (measured 0.995 of hydrostatic; with the old sign of the correction
  // they lost it, 0.94 at 0.5 s).
  EXPECT_NEAR(pbed / rgh, 1., 0.02) << "bed " << pbed << " Pa vs rho g H " << rgh;
  EXPECT_NEAR(pbed / (rho0 * g * (H - 0.5 * d0)), 1., 0.02);
  EXPECT_NEAR(bed_layer / nbed / (rho0 * g * (H + 0.5 * d0)), 1., 0.02);
  // the probe interpolation reads the same field at mid-depth
  EXPECT_NEAR(mid / nmid / (rho0 * g * 0.5 * H), 1., 0.02) << name_of(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Boundaries, HydrostaticTank,
                         ::testing::Values(scene::Boundary::paper, scene::Boundary::adami),
                         [](const auto& p) { return std::string(name_of(p.param)); });

// ---------------------------------------------------------------------------
// A still tank for 2 s under the long-time schemes: the first fluid row holds
// rho g (H - y) within 1 %, and the water stays still. "adami": the Adami wall
// with the Riemann front at eta = 1000, Molteni-Colagrossi diffusion without
// its hydrostatic part, Lennard-Jones and shifting (the long-term scenes'
// scheme before the Riemann wall); "riemann": the Riemann wall, the Riemann
// front at eta = 3, the continuity equation's Riemann dissipation, Wendland
// C2 at h = 2 d0, shifting, no Lennard-Jones.
class StillTank : public ::testing::TestWithParam<scene::Boundary> {};

TEST_P(StillTank, FirstRowHoldsTheHeadForTwoSeconds) {
  const double H = 0.3, Wd = 0.3, d0 = 0.01, g = 9.81, rho0 = 1000.;
  scene::Scene c;
  c.source = "test_sph_physics.cpp";
  c.probes.heights = {0.};  // a scene the solver validates
  c.sph.d0 = d0;
  c.fluid.c0 = 20. * std::sqrt(g * H);
  c.fluid.g = g;
  c.geometry.h0 = H;
  c.geometry.v0 = 0.;
  c.physics.compressible = false;  // water at rest: the incompressible model at an artificial c0
  c.physics.gravity = c.physics.viscosity = c.physics.shifting = true;
  c.sph.diffusion_hydrostatic = true;
  c.sph.front = scene::Front::riemann;
  c.sph.boundary = GetParam();
  if (GetParam() == scene::Boundary::riemann) {
    c.sph.kernel = scene::SmoothingKernel::wendland;
    c.sph.h_over_d0 = 2.;
    c.sph.riemann_eta = 3.;
    c.sph.riemann_continuity = true;
  } else {
    c.physics.density_diffusion = c.physics.lennard_jones = true;
    c.sph.lj_D = 5. * g * H;
    c.sph.riemann_eta = 1000.;
  }
  const Tait eos(rho0, c.fluid.c0, c.fluid.gamma);
  auto hydro = [&](double y) { return y < H ? rho0 * g * (H - y) : 0.; };
  const double t = c.boundary_layers() * d0;
  Particles P;
  add_fluid_block(P, 0., Wd, 0., H, d0, 0., 0., eos, hydro);
  add_boundary_block(P, Kind::bed, 0., Wd, -t, 0., d0, rho0, 0., 1., eos, hydro);
  add_boundary_block(P, Kind::wall, -t, 0., -t, 0., d0, rho0, 0., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, Wd, Wd + t, -t, 0., d0, rho0, 0., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, -t, 0., 0., 1.5 * H, d0, rho0, 1., 0., eos, hydro);
  add_boundary_block(P, Kind::wall, Wd, Wd + t, 0., 1.5 * H, d0, rho0, -1., 0., eos, hydro);
  Solver S(c, P);
  // The first row (y < d0) across the middle half, averaged over each 0.25 s
  // window: the column rings at its acoustic period 4 H / c0 (0.06 s).
  // The start from the exact hydrostatic state rather than the discrete one
  // sets the water moving a little at first; still means that this motion
  // does not grow: the largest speed over the second second is what counts.
  const double row = rho0 * g * (H - 0.5 * d0);
  double vmax = 0.;
  for (int w = 0; w < 8; ++w) {
    double sum = 0.;
    int n = 0;
    for (int k = 1; k <= 50; ++k) {
      const double ts = 0.25 * w + 0.005 * k;
      while (S.time() < ts - 1e-12) S.step(ts);
      const auto& Q = S.particles();
      for (std::size_t i = 0; i < Q.size(); ++i) {
        if (Q.kind[i] != Kind::fluid) continue;
        if (w >= 4) vmax = std::max(vmax, std::hypot(Q.u[i], Q.v[i]));
        if (Q.x[i] < 0.25 * Wd || Q.x[i] > 0.75 * Wd || Q.y[i] >= d0) continue;
        sum += Q.p[i];
        ++n;
      }
    }
    ASSERT_GT(n, 300);
    std::printf("%s: %.2f-%.2f s: first row %.4f of rho g (H - d0/2)\n", name_of(GetParam()), 0.25 * w,
                0.25 * (w + 1), sum / n / row);
    EXPECT_NEAR(sum / n / row, 1., 0.01) << "window " << w;
  }
  // Still: the largest particle speed over 1-2 s stays below 1 % of the
  // column's collapse speed sqrt(g H) (1.7 m/s).
  std::printf("%s: largest particle speed over 1-2 s %.4f m/s\n", name_of(GetParam()), vmax);
  EXPECT_LT(vmax, 0.01 * std::sqrt(g * H));
  const auto& Q = S.particles();
  for (std::size_t i = 0; i < Q.size(); ++i) {
    if (Q.kind[i] != Kind::fluid) continue;
    EXPECT_GT(Q.y[i], 0.) << "through the bed";
    EXPECT_LT(Q.y[i], 1.05 * H) << "jumped";
  }
}

INSTANTIATE_TEST_SUITE_P(Walls, StillTank, ::testing::Values(scene::Boundary::adami, scene::Boundary::riemann),
                         [](const auto& p) { return std::string(name_of(p.param)); });

// ---------------------------------------------------------------------------
// 1D water hammer, no free surface (periodic in y): the wall pressure holds
// rho0 c0 v0 until the relief from the free back end returns at 2 L / c0.
class WaterHammer : public ::testing::TestWithParam<scene::Boundary> {};

TEST_P(WaterHammer, PlateauIsJoukowsky) {
  const double Lw = 0.5, Hy = 0.1, d0 = 0.005, rho0 = 1000., c0 = 100., v0 = 0.2;
  scene::Scene c;
  c.source = "test_sph_physics.cpp";
  c.probes.heights = {0.};  // a scene the solver validates
  c.sph.d0 = d0;
  c.fluid.c0 = c0;
  c.physics.density_diffusion = true;
  c.sph.boundary = GetParam();
  SolverOptions o;
  o.periodic = {true, 0., Hy};
  const Tait eos(rho0, c0, c.fluid.gamma);
  auto zero = [](double) { return 0.; };
  Particles P;
  add_fluid_block(P, 0., Lw, 0., Hy, d0, v0, 0., eos, zero);
  add_boundary_block(P, Kind::wall, Lw, Lw + 3 * d0, 0., Hy, d0, rho0, -1., 0., eos, zero);
  Solver S(c, P, o);
  const double pJ = compare::joukowsky(rho0, c0, v0);
  const double T = 2. * Lw / c0;
  double sum = 0., worst = 0.;
  int n = 0;
  for (int k = 1; k <= 100; ++k) {
    const double ts = k * 0.01 * T;
    while (S.time() < ts) S.step(ts);
    if (ts < 0.1 * T || ts > 0.9 * T) continue;
    const ProbeReading r = probe(S.particles(), S.cells(), S.kernel(), Lw, 0.5 * Hy);
    sum += r.p;
    worst = std::max(worst, std::abs(r.p / pJ - 1.));
    ++n;
  }
  const double plateau = sum / n;
  const double tait = compare::tait_stopping_shock(rho0, c0, v0, c.fluid.gamma).p;
  EXPECT_NEAR(plateau / pJ, 1., 0.02) << name_of(GetParam());
  EXPECT_NEAR(plateau / tait, 1., 0.02) << name_of(GetParam());
  EXPECT_LT(worst, 0.05) << name_of(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Boundaries, WaterHammer,
                         ::testing::Values(scene::Boundary::paper, scene::Boundary::adami),
                         [](const auto& p) { return std::string(name_of(p.param)); });

// ---------------------------------------------------------------------------
// The paper's scene at d0 = 0.02 m to 5e-4 s: field peak within 10 % of p_J;
// the run file holds what the run saw.
TEST(PaperScene, CoarseFieldPeakNearJoukowsky) {
  // The paper's scheme (front "none"): at 25 particles over the depth the
  // Riemann dissipation smears the front to 0.89 p_J by 5e-4 s (docs/performance.md).
  const auto s = paper_scene({"sph.d0=0.02", "run.end_time=5e-4", "run.snapshot_times=[3e-4, 5e-4]",
                              "sph.front=\"none\""});
  const auto dir = temp_dir("paper");
  RunOptions opt;
  opt.out_dir = dir;
  opt.progress = false;
  const RunSummary sum = run(s, opt);
  const compare::Record r = compare::read_sph(sum.file);
  const double pJ = s.p_J();
  for (double ts : {3e-4, 5e-4}) {
    const double p = compare::at(r.t, r.p_max, ts);
    EXPECT_NEAR(p / pJ, 1., 0.10) << "ST " << ts;
  }
  ASSERT_EQ(r.snapshots.size(), 2u);
  EXPECT_NEAR(r.snapshots[0].t, 3e-4, 1e-15);
  EXPECT_EQ(r.heights, s.probes.heights);
  EXPECT_EQ(r.probe.size(), s.probes.heights.size());
  // One sample per interval, from t = 0 to the end.
  EXPECT_EQ(r.t.size(), static_cast<std::size_t>(std::lround(5e-4 / s.probes.interval)) + 1);
  EXPECT_TRUE(std::filesystem::exists(sum.xdmf));
  std::filesystem::remove_all(dir);
}

// The configuration the paper scenes ship (Adami wall, Riemann front with
// eta = 1000, every term on) at d0 = 0.01 m, 50 particles over the depth:
// field peak within 8 % of p_J at 3e-4 and 5e-4 s, and the bed probe within
// 3 % RMS of the acoustic series over the plateau 0.1-0.9 h0/c0.
TEST(PaperScene, ShippedConfigurationHoldsJoukowskyAndTheAcousticPlateau) {
  const auto s = paper_scene({"sph.d0=0.01", "run.end_time=5e-4", "run.snapshot_times=[]"});
  ASSERT_EQ(s.sph.boundary, scene::Boundary::adami);
  ASSERT_EQ(s.sph.front, scene::Front::riemann);
  const auto dir = temp_dir("shipped");
  RunOptions opt;
  opt.out_dir = dir;
  opt.progress = false;
  const compare::Record r = compare::read_sph(run(s, opt).file);
  const double pJ = s.p_J(), tA = s.acoustic_time();
  for (double ts : {3e-4, 5e-4}) {
    const double p = compare::at(r.t, r.p_max, ts);
    std::printf("shipped configuration, d0 = 0.01: field peak %.4f p_J at ST %.0e s\n", p / pJ, ts);
    EXPECT_NEAR(p / pJ, 1., 0.08) << "ST " << ts;
  }
  auto ac = [&](double t) {
    return compare::acoustic_wall_pressure(s.probes.heights[0], t, s.geometry.h0, s.fluid.c0, pJ);
  };
  const auto e = compare::window_error(r.t, r.probe[0], ac, 0.1 * tA, 0.9 * tA, pJ);
  std::printf("shipped configuration, d0 = 0.01: bed plateau RMS %.2f %% of p_J\n", 100. * e.rms_rel);
  EXPECT_GT(e.samples, 50);
  EXPECT_LT(e.rms_rel, 0.03);
  std::filesystem::remove_all(dir);
}

// Where the probes sit across the wall: on the face (the default) or 1.5 h
// inside the water, as DualSPHysics' MeasureTool does. Over the plateau both
// read the acoustic series; this measures the difference.
TEST(PaperScene, ProbePositionAcrossTheWallChangesTheBedReadingLittle) {
  const double d0 = 0.01;
  // The paper's scheme: no Riemann front, no shifting.
  const auto face = paper_scene({"sph.d0=0.01", "run.end_time=4e-4", "run.snapshot_times=[]",
                                 "sph.front=\"none\"", "physics.shifting=false"});
  const auto inside = paper_scene({"sph.d0=0.01", "run.end_time=4e-4", "run.snapshot_times=[]",
                                   "sph.front=\"none\"", "physics.shifting=false",
                                   "probes.x_offset=" + std::to_string(1.5 * 1.3 * d0)});
  const auto dir = temp_dir("probes");
  RunOptions opt;
  opt.out_dir = dir;
  opt.progress = false;
  const auto rf = compare::read_sph(run(face, opt).file);
  std::filesystem::rename(dir / "impact-c1400.h5", dir / "face.h5");
  const auto ri = compare::read_sph(run(inside, opt).file);
  const double pJ = face.p_J(), tA = face.acoustic_time();
  auto ac = [&](double t) { return compare::acoustic_wall_pressure(0.01, t, 0.5, 1400., pJ); };
  const auto ef = compare::window_error(rf.t, rf.probe[0], ac, 0.1 * tA, 0.9 * tA, pJ);
  const auto ei = compare::window_error(ri.t, ri.probe[0], ac, 0.1 * tA, 0.9 * tA, pJ);
  std::printf("bed probe plateau RMS vs acoustic series: face %.2f %%, 1.5 h inside %.2f %% of p_J\n",
              100. * ef.rms_rel, 100. * ei.rms_rel);
  EXPECT_LT(ef.rms_rel, 0.06);
  EXPECT_LT(ei.rms_rel, 0.06);
  // The choice matters less than the discretisation error of either reading.
  const auto diff = compare::window_error(
      rf.t, rf.probe[0], [&](double t) { return compare::at(ri.t, ri.probe[0], t); }, 0.1 * tA,
      0.9 * tA, pJ);
  std::printf("face minus inside: RMS %.2f %%, peak %.2f %% of p_J\n", 100. * diff.rms_rel,
              100. * diff.peak_rel);
  EXPECT_LT(diff.rms_rel, std::max(ef.rms_rel, ei.rms_rel));
  std::filesystem::remove_all(dir);
}

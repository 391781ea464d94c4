/// \file test_compare_tables.cpp
/// \brief The tables and the regression check: a closed-form run (the wall
///        at Joukowsky) agrees with the acoustic series on the bed plateau,
///        before the free surface is heard, and not after the relief; its
///        impulse is p_J times the window; a run off by a known amount shows
///        that amount; `check` passes the one and names the other.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "impact/compare/check.hpp"
#include "impact/compare/columns.hpp"
#include "impact/compare/results.hpp"
#include "impact/compare/solvers.hpp"
#include "impact/compare/reference.hpp"
#include "impact/compare/summary.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/scene.hpp"

using namespace impact;
namespace fs = std::filesystem;

namespace {

/// The coarse paper-like scene of the OpenFOAM tests (h0 0.5, v0 10, L 4, c0 1400).
scene::Scene strip() { return scene::load(IMPACT_SOURCE_DIR "/tests/foam/coarse.toml", {}, "strip"); }

/// A run of the test's own making: its field peak p_J times `peak` at the
/// wall's foot, no wall force, CT 1 s.
compare::Record made_run(compare::Record r, const scene::Scene& s, const std::string& solver,
                         const std::string& settings, double peak) {
  r.solver = solver;
  r.source = "built in the test";
  r.settings = settings;
  r.p_max.assign(r.t.size(), peak * s.p_J());
  r.p_max_x.assign(r.t.size(), s.geometry.L);
  r.p_max_y.assign(r.t.size(), 0.);
  r.wall_force.assign(r.t.size(), 0.);
  r.ct_s = 1.;
  return r;
}

/// A closed-form run: the wall holds Joukowsky at every probe for the whole
/// run (p_J above the hydrostatic pressure), its field peak p_J times `peak`.
/// Causality makes it the strip's solution at height y until the free
/// surface's rarefaction arrives there, t = (h0 - y) / c0; after that the
/// strip relieves and this run does not.
compare::Record joukowsky_run(const scene::Scene& s, const std::string& solver, double peak) {
  compare::Record r;
  r.heights = s.probes.heights;
  r.probe.assign(r.heights.size(), {});
  const auto n = static_cast<std::size_t>(std::llround(s.run.end_time / s.probes.interval));
  for (std::size_t i = 0; i <= n; ++i) {
    r.t.push_back(static_cast<double>(i) * s.probes.interval);
    for (std::size_t k = 0; k < r.heights.size(); ++k) r.probe[k].push_back(s.p_J() + s.hydrostatic(r.heights[k]));
  }
  return made_run(std::move(r), s, solver, "closed form", peak);
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("impact-tables-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST(Tables, JoukowskyRunsAgainstTheReferencesAndEachOther) {
  const scene::Scene s = strip();
  const auto in = compare::make_inputs(s, "strip", joukowsky_run(s, "sph", 1.), joukowsky_run(s, "foam", 1.03));
  const auto T = compare::make_tables(in);
  int sph_rows = 0;
  for (const auto& r : T.very_short) {
    if (r.solver == "sph") {
      EXPECT_NEAR(r.rel_err, 0., 1e-12);
      ++sph_rows;
    } else if (r.solver == "foam") {
      EXPECT_NEAR(r.rel_err, 0.03, 1e-12);
    } else if (r.solver == "paper-sph" && r.st == 3e-4) {
      EXPECT_NEAR(r.peak_pa, 13.8e6, 1.);  // SPEC 5, Table 1
    }
  }
  EXPECT_EQ(sph_rows, 2);
  ASSERT_EQ(T.wall_agreement.size(), 9u);  // 3 pairs x 3 windows
  for (const auto& r : T.wall_agreement) {
    EXPECT_GT(r.samples, 10) << r.pair << " " << r.window;
    if (r.pair == "sph-foam") {
      EXPECT_LT(r.rms_rel, 1e-12) << r.window;  // the same wall pressure
    } else if (r.window == "plateau") {
      // 0.1-0.9 h0/c0 at the bed probe: before the surface is heard there
      EXPECT_LT(r.rms_rel, 2e-3) << r.pair;
    } else if (r.window == "relief") {
      // 1.05-1.4 h0/c0: the strip has relieved, the closed-form run has not
      EXPECT_GT(r.rms_rel, 0.05) << r.pair;
    }
  }
  // The impulse at each probe: the constant p_J over the window, hydrostatic part removed.
  for (const auto& r : T.impulse) {
    EXPECT_NEAR(r.cooker_peregrine, compare::pressure_impulse(r.y, 0.5, 1000., 10.), 1e-9);
    if (!std::isfinite(r.y)) continue;  // the whole wall: from the wall force, 0 in these runs
    ASSERT_TRUE(r.sph && r.foam);
    EXPECT_NEAR(*r.sph, s.p_J() * r.window_s, 1e-6 * s.p_J() * r.window_s) << r.y;
  }
  // The runs end at 1 ms: the short-term rows say so instead of inventing a value.
  for (const auto& r : T.short_term)
    if (r.solver == "sph") {
      EXPECT_FALSE(r.peak_pa);
      EXPECT_NE(r.status.find("not run"), std::string::npos);
    }
}

TEST(Tables, AcousticReferenceHoldsJoukowskyAtTheBedUntilTheAcousticTime) {
  const scene::Scene s = strip();
  const auto in = compare::make_inputs(s, "strip", std::nullopt, std::nullopt);
  const double tA = s.acoustic_time();
  for (std::size_t i = 0; i < in.acoustic.t.size(); ++i)
    if (in.acoustic.t[i] > 0.05 * tA && in.acoustic.t[i] < 0.95 * tA) {
      EXPECT_NEAR(in.acoustic.probe[0][i] / s.p_J(), 1., 2e-3) << in.acoustic.t[i];
    }
  EXPECT_LT(in.acoustic.t.back(), 2. * s.geometry.L / s.fluid.c0);
}

TEST(Check, PassesRowsInsideAndNamesEveryRowOutside) {
  const scene::Scene s = strip();
  const fs::path dir = temp_dir("check");
  // Two closed-form runs: the wall at Joukowsky, field peaks p_J and 1.06 p_J.
  const auto in = compare::make_inputs(s, "strip", joukowsky_run(s, "sph", 1.), joukowsky_run(s, "foam", 1.06));
  compare::write_tables(in, compare::make_tables(in), dir);
  write(dir / "tol.toml", R"(
[very_short]
sph = 0.01        # the run's peak is p_J
foam = 0.05       # 6 % high: out
sph-foam = 0.10   # 6 % apart: in
[wall_agreement.plateau]
sph-acoustic = { rms = 0.01, peak = 0.01 }  # before the surface is heard the strip holds p_J: in
sph-foam = { rms = 0.001 }                  # the same wall pressure: in
[wall_agreement.relief]
sph-acoustic = { rms = 0.1 }  # the strip has relieved, the run has not: out
)");
  const auto res = compare::check(dir / "tol.toml", {dir});
  int fails = 0, foam_fails = 0;
  for (const auto& r : res) {
    fails += !r.pass;
    if (!r.pass && r.what.find("foam c0 = 1400") != std::string::npos) ++foam_fails;
  }
  int relief_fails = 0;
  for (const auto& r : res) relief_fails += !r.pass && r.what.find("relief window") != std::string::npos;
  EXPECT_EQ(foam_fails, 2);  // both very-short STs
  EXPECT_EQ(relief_fails, 1);
  EXPECT_EQ(fails, 3);
  EXPECT_EQ(res.size(), 2u + 2u + 2u + 2u + 1u + 1u);

  // Selecting one ST checks that ST's rows only.
  write(dir / "tol_st.toml", "[very_short]\nst = [3.0e-4]\nfoam = 0.05\n");
  const auto res_st = compare::check(dir / "tol_st.toml", {dir});
  ASSERT_EQ(res_st.size(), 1u);
  EXPECT_FALSE(res_st[0].pass);
  EXPECT_NE(res_st[0].what.find("ST = 0.0003 s"), std::string::npos) << res_st[0].what;

  // A tolerance for data that is not there fails rather than passes.
  write(dir / "tol2.toml", "[wall_agreement.relief]\nsph-nothing = { rms = 1.0 }\n");
  const auto res2 = compare::check(dir / "tol2.toml", {dir});
  ASSERT_EQ(res2.size(), 1u);
  EXPECT_FALSE(res2[0].pass);
  fs::remove_all(dir);
}

TEST(Check, RefusesAMalformedToleranceFileNamingIt) {
  const fs::path dir = temp_dir("bad");
  write(dir / "very_short.csv", "solver,c0,st,peak_pa,pj_pa,rel_err,ct_s\n");
  fs::copy_file(IMPACT_SOURCE_DIR "/tests/foam/coarse.toml", dir / "scene.toml");  // an acoustic scene's folder
  write(dir / "syntax.toml", "[very_short]\nsph = = 0.1\n");
  write(dir / "unknown.toml", "[very_short]\nsph_typo = 0.1\n");
  write(dir / "negative.toml", "[very_short]\nsph = -0.1\n");
  for (const char* f : {"syntax.toml", "unknown.toml", "negative.toml"}) {
    try {
      (void)compare::check(dir / f, {dir});
      ADD_FAILURE() << f << " was accepted";
    } catch (const compare::ReadError& e) {
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
  }
  write(dir / "ok.toml", "[very_short]\nsph = 0.1\n");
  write(dir / "very_short.csv", "solver,c0,st,peak_pa,pj_pa,rel_err,ct_s\nsph,1400,0.0003,1\n");
  EXPECT_THROW((void)compare::check(dir / "ok.toml", {dir}), compare::ReadError);  // truncated row
  fs::remove_all(dir);
}

TEST(Check, RefusesAFolderWithoutItsScene) {
  const fs::path dir = temp_dir("noscene");
  write(dir / "very_short.csv", "solver,c0,st,peak_pa,pj_pa,rel_err,ct_s\n");
  write(dir / "tol.toml", "[very_short]\nsph = 0.1\n");
  try {
    (void)compare::check(dir / "tol.toml", {dir});
    ADD_FAILURE() << "a folder without scene.toml was checked";
  } catch (const compare::ReadError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "scene.toml").string()), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(Results, AFolderReadsBackIntoTheRowsItWasWrittenFrom) {
  // Every row table and the run-up series through their columns: what
  // report wrote is what check and summary get, to the 10 digits written.
  const scene::Scene s = strip();
  const fs::path dir = temp_dir("results") / "strip";
  auto foam = joukowsky_run(s, "foam", 1.03);
  foam.water_mass.assign(foam.t.size(), 4000.);
  foam.water_mass.back() = 4000.4;
  const auto in = compare::make_inputs(s, "strip", joukowsky_run(s, "sph", 1.), foam);
  const auto T = compare::make_tables(in);
  compare::write_tables(in, T, dir);
  const compare::Results R = compare::read_results(dir);
  EXPECT_EQ(R.scene.regime(), scene::Regime::acoustic);
  ASSERT_TRUE(R.very_short && R.wall_agreement && R.wall_impulse && R.short_term && R.runup && R.runs && R.foam_series);
  EXPECT_FALSE(R.long_term);
  auto near = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::abs(a - b) <= 1e-9 * std::abs(b); };
  auto near_opt = [&](const std::optional<double>& a, const std::optional<double>& b) {
    return a.has_value() == b.has_value() && (!a || near(*a, *b));
  };
  ASSERT_EQ(R.very_short->size(), T.very_short.size());
  for (std::size_t i = 0; i < T.very_short.size(); ++i) {
    const auto &a = (*R.very_short)[i], &b = T.very_short[i];
    EXPECT_EQ(a.solver, b.solver);
    EXPECT_TRUE(near(a.c0, b.c0) && near(a.st, b.st) && near(a.peak_pa, b.peak_pa) && near(a.pj_pa, b.pj_pa) &&
                near(a.rel_err, b.rel_err) && near_opt(a.ct_s, b.ct_s))
        << "very_short row " << i;
  }
  ASSERT_EQ(R.wall_agreement->size(), T.wall_agreement.size());
  for (std::size_t i = 0; i < T.wall_agreement.size(); ++i) {
    const auto &a = (*R.wall_agreement)[i], &b = T.wall_agreement[i];
    EXPECT_TRUE(a.pair == b.pair && a.window == b.window && near(a.rms_rel, b.rms_rel) && near(a.peak_rel, b.peak_rel))
        << "wall_agreement row " << i;
  }
  ASSERT_EQ(R.wall_impulse->size(), T.impulse.size());
  for (std::size_t i = 0; i < T.impulse.size(); ++i) {
    const auto &a = (*R.wall_impulse)[i], &b = T.impulse[i];
    EXPECT_TRUE(near(a.y, b.y) && near(a.window_s, b.window_s) && near(a.cooker_peregrine, b.cooker_peregrine) &&
                near_opt(a.sph, b.sph) && near_opt(a.foam, b.foam))
        << "wall_impulse row " << i;
  }
  ASSERT_EQ(R.short_term->size(), T.short_term.size());
  for (std::size_t i = 0; i < T.short_term.size(); ++i) {
    const auto &a = (*R.short_term)[i], &b = T.short_term[i];
    EXPECT_TRUE(a.solver == b.solver && a.status == b.status && near_opt(a.peak_pa, b.peak_pa) &&
                near_opt(a.mean_pa, b.mean_pa) && near_opt(a.repro_rel, b.repro_rel))
        << "short_term row " << i << ": " << a.status;
  }
  EXPECT_EQ(R.runup->t.size(), T.short_series.t.size());
  ASSERT_EQ(R.runs->size(), 2u);
  EXPECT_EQ((*R.runs)[1].settings, "closed form");
  EXPECT_EQ((*R.runs)[1].source, "built in the test");
  ASSERT_EQ(R.foam_series->water_mass.size(), foam.t.size());
  EXPECT_DOUBLE_EQ(R.foam_series->water_mass.back(), 4000.4);
  EXPECT_TRUE(R.foam_series->e_kinetic.empty());  // an optional column the run does not have

  // check on the folder read back: the mass drift is 1e-4 of the first sample
  write(dir.parent_path() / "mass.toml", "[short_term]\nmass = 2.0e-4\n");
  const auto res = compare::check_results(dir.parent_path() / "mass.toml", {R});
  ASSERT_EQ(res.size(), 1u);
  EXPECT_NEAR(res[0].value, 1e-4, 1e-12);
  EXPECT_TRUE(res[0].pass);
  // A folder without an OpenFOAM run (./Allrun --sph-only): the mass target
  // is listed as not met, with the reason, and the check goes on.
  fs::rename(dir / "series_foam.csv", dir / "series_foam.kept");
  const auto sph_only = compare::check_results(dir.parent_path() / "mass.toml", {compare::read_results(dir)});
  ASSERT_EQ(sph_only.size(), 1u);
  EXPECT_FALSE(sph_only[0].pass);
  EXPECT_NE(sph_only[0].what.find("no OpenFOAM run"), std::string::npos) << sph_only[0].what;
  fs::rename(dir / "series_foam.kept", dir / "series_foam.csv");

  // A table whose header is not its columns is refused, the file named.
  write(dir / "wall_agreement.csv", "c0,window,pair,rms_rel,peak_rel\n1400,plateau,sph-foam,0,0\n");
  try {
    (void)compare::read_results(dir);
    ADD_FAILURE() << "a reordered header was read";
  } catch (const compare::ReadError& e) {
    EXPECT_NE(std::string(e.what()).find("wall_agreement.csv: header"), std::string::npos) << e.what();
  }
  fs::remove_all(dir.parent_path());
}

TEST(Summary, CollectsEveryScenesRowsAndListsTheMissedTargets) {
  const scene::Scene s = strip();
  const fs::path dir = temp_dir("summary"), scene_dir = dir / "strip";
  const auto in = compare::make_inputs(s, "strip", joukowsky_run(s, "sph", 1.), joukowsky_run(s, "foam", 1.06));
  compare::write_tables(in, compare::make_tables(in), scene_dir);
  write(dir / "targets.toml", "[very_short]\nst = [5.0e-4]\nsph = 0.01\nfoam = 0.05\n");
  compare::write_summary({scene_dir}, dir, dir / "targets.toml");
  const compare::Csv own = compare::read_csv(scene_dir / "very_short.csv");
  const compare::Csv all = compare::read_csv(dir / "very_short.csv");
  EXPECT_EQ(all.columns.front(), "scene");
  EXPECT_EQ(all.rows.size(), own.rows.size());
  std::ifstream f(dir / "REPORT.md");
  const std::string report((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("## Very short term"), std::string::npos);
  EXPECT_NE(report.find("1 of 2 comparisons meet the targets"), std::string::npos) << report;
  EXPECT_NE(report.find("foam c0 = 1400, ST = 0.0005 s"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Markdown, ATableShowsItsHeadedColumnsInTheCsvOrderEachInItsFormat) {
  // The short-term table through its columns: c0 is a CSV column only, a
  // missing value is "-", the change in % (the dam-break table's Markdown
  // is checked with its CSV in test_experiment).
  compare::ShortTermRow q;
  q.solver = "foam";
  q.c0 = 1400.;
  q.st = 0.009;
  q.peak_pa = 6292.6;
  q.repro_rel = 0.25087;
  q.status = "not reproducible";
  const std::string sm = compare::columns::markdown(compare::columns::short_term, {q});
  EXPECT_EQ(sm, "| solver | ST [s] | gauge [Pa] | absolute [Pa] | y [m] | mean 6-10 ms [Pa] | v0 x 1.01 change | CT [s] | "
                "status |\n|---|---|---|---|---|---|---|---|---|\n| " +
                    compare::long_name("foam") + " | 0.009 | 6293 | - | - | - | 25.1 % | - | not reproducible |\n");
}

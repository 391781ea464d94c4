/// \file test_plan.cpp
/// \brief The run plan: a run's stamp (64-bit FNV-1a of the solver, the
///        scene's text and the overrides), when a run counts as up to date,
///        its command line, and the local runner (exit codes, output files,
///        the time limit).
#include "impact/h5/h5.hpp"
#include "impact/h5/run_file.hpp"
#include "impact/plan/run.hpp"
#include "impact/plan/runner.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace impact;

namespace {

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

using impact::test::read_text;

}  // namespace

// The FNV-1a values were computed outside the suite (Python, from the
// published offset basis 14695981039346656037 and prime 1099511628211; its
// "a" gives af63dc4c8601ec8c, the published test vector).
TEST(Plan, StampIsFnv1aOfSolverSceneTextAndOverrides) {
  const fs::path d = test::temp_dir("plan-stamp");
  write(d / "s.toml", "[geometry]\nh0 = 1\n");
  plan::RunSpec r{plan::Solver::sph, d / "s.toml", {}, d, d / "s.h5"};
  EXPECT_EQ(plan::stamp(r), "19afffc1817f6fd8");
  r.solver = plan::Solver::foam;
  r.sets = {"sph.d0=0.1"};
  EXPECT_EQ(plan::stamp(r), "f3b41b34d45f21ed");
}

TEST(Plan, StampFollowsTheTextNotThePath) {
  const fs::path d = test::temp_dir("plan-stamp-path");
  write(d / "a.toml", "[geometry]\nh0 = 1\n");
  write(d / "b.toml", "[geometry]\nh0 = 1\n");
  const plan::RunSpec a{plan::Solver::sph, d / "a.toml", {"run.end_time=1"}, d, d / "a.h5"};
  plan::RunSpec b{plan::Solver::sph, d / "b.toml", {"run.end_time=1"}, d / "x", d / "x" / "b.h5"};
  EXPECT_EQ(plan::stamp(a), plan::stamp(b));
  write(d / "b.toml", "[geometry]\nh0 = 2\n");
  EXPECT_NE(plan::stamp(a), plan::stamp(b));
  write(d / "b.toml", "[geometry]\nh0 = 1\n");
  b.sets.push_back("sph.d0=0.1");
  EXPECT_NE(plan::stamp(a), plan::stamp(b));
  b.sets = {"run.end_time=2"};
  EXPECT_NE(plan::stamp(a), plan::stamp(b));
  EXPECT_THROW((void)plan::stamp({plan::Solver::sph, d / "missing.toml", {}, d, d / "m.h5"}), std::runtime_error);
}

TEST(Plan, FoamRunIsUpToDateWithItsStampAndComplete) {
  const fs::path d = test::temp_dir("plan-foam");
  write(d / "s.toml", "x = 1\n");
  const fs::path c = d / "case";
  fs::create_directories(c);
  const plan::RunSpec r{plan::Solver::foam, d / "s.toml", {}, c, c};
  const std::string st = plan::stamp(r);
  EXPECT_FALSE(plan::up_to_date(r, st));  // no stamp, no COMPLETE
  plan::write_stamp(r, st);
  EXPECT_FALSE(plan::up_to_date(r, st));  // the run did not finish
  write(c / "COMPLETE", "CT 1 s\n");
  EXPECT_TRUE(plan::up_to_date(r, st));
  EXPECT_FALSE(plan::up_to_date(r, "0000000000000000"));  // made from something else
  plan::clear_stamp(r);
  EXPECT_FALSE(plan::up_to_date(r, st));
}

TEST(Plan, SphRunIsUpToDateOnlyWhenItsRunFileSaysComplete) {
  const fs::path d = test::temp_dir("plan-sph");
  write(d / "s.toml", "x = 1\n");
  const plan::RunSpec r{plan::Solver::sph, d / "s.toml", {}, d, d / "run.h5"};
  const std::string st = plan::stamp(r);
  plan::write_stamp(r, st);
  EXPECT_FALSE(plan::up_to_date(r, st));  // no run file
  write(r.output, "not an HDF5 file");
  EXPECT_FALSE(plan::up_to_date(r, st));  // unreadable
  {
    const h5::File f = h5::File::create(r.output);
    h5::write_attr(f.id(), h5::run_file::attr::complete, std::int64_t{0});
  }
  EXPECT_FALSE(plan::up_to_date(r, st));  // interrupted
  {
    const h5::File f = h5::File::create(r.output);
    h5::write_attr(f.id(), h5::run_file::attr::complete, std::int64_t{1});
  }
  EXPECT_TRUE(plan::up_to_date(r, st));
}

TEST(Plan, CommandIsTheSolversOwn) {
  const plan::Tools t{"/b/sph/sph", "/r/foam_case/Allrun", 3};
  const plan::RunSpec s{plan::Solver::sph, "/s/x.toml", {"a.b=1", "c.d=2"}, "/o/sph", "/o/sph/x.h5"};
  EXPECT_EQ(plan::command(s, t), (std::vector<std::string>{"/b/sph/sph", "run", "/s/x.toml", "--out", "/o/sph", "--name",
                                                           "x", "--set", "a.b=1", "--set", "c.d=2"}));
  const plan::RunSpec f{plan::Solver::foam, "/s/x.toml", {"a.b=1"}, "/o/foam", "/o/foam"};
  EXPECT_EQ(plan::command(f, t), (std::vector<std::string>{"/r/foam_case/Allrun", "/s/x.toml", "--out", "/o/foam",
                                                           "--np", "3", "--set", "a.b=1"}));
}

TEST(Plan, ScheduleGivesTheCaseItsRanksByItsMeshAndTheSphTheCoresLeft) {
  // A small case runs on one rank, the SPH beside it on the other cores.
  const plan::Schedule quick = plan::schedule(5120., 0, false, 2);
  EXPECT_EQ(quick.np, 1);
  EXPECT_TRUE(quick.side_by_side);
  EXPECT_EQ(quick.sph_threads, 1);
  // A large case takes every core; the SPH runs before it, on its own threads.
  const plan::Schedule full = plan::schedule(40000., 0, false, 2);
  EXPECT_EQ(full.np, 2);
  EXPECT_FALSE(full.side_by_side);
  EXPECT_EQ(full.sph_threads, 0);
  // --np is kept; the cores it leaves go to the SPH.
  const plan::Schedule asked = plan::schedule(40000., 3, false, 8);
  EXPECT_EQ(asked.np, 3);
  EXPECT_TRUE(asked.side_by_side);
  EXPECT_EQ(asked.sph_threads, 5);
  // Nothing beside the SPH without OpenFOAM runs, or on one core.
  EXPECT_FALSE(plan::schedule(5120., 0, true, 2).side_by_side);
  const plan::Schedule one = plan::schedule(5120., 0, false, 1);
  EXPECT_EQ(one.np, 1);
  EXPECT_FALSE(one.side_by_side);
  // An SPH run's threads reach its command line, and are not part of its stamp.
  const fs::path d = test::temp_dir("plan-threads");
  write(d / "x.toml", "[geometry]\nh0 = 1\n");
  plan::RunSpec r{plan::Solver::sph, d / "x.toml", {}, d, d / "x.h5"};
  const std::string st = plan::stamp(r);
  r.threads = 1;
  const auto argv = plan::command(r, plan::Tools{"sph", "Allrun", 1});
  ASSERT_GE(argv.size(), 2u);
  EXPECT_EQ(argv[argv.size() - 2], "--threads");
  EXPECT_EQ(argv.back(), "1");
  EXPECT_EQ(plan::stamp(r), st);
}

TEST(Runner, ExitCodeAndOutputFiles) {
  const fs::path d = test::temp_dir("runner");
  const plan::Exit x = plan::run_local({{"sh", "-c", "echo out; echo err >&2; exit 3"}, d / "o", d / "e"});
  EXPECT_EQ(x.code, 3);
  EXPECT_FALSE(x.killed);
  EXPECT_EQ(read_text(d / "o"), "out\n");
  EXPECT_EQ(read_text(d / "e"), "err\n");
  // one file for both, and standard error echoed: the file still gets it
  const plan::Exit y = plan::run_local({{"sh", "-c", "echo out; echo err >&2"}, d / "b", d / "b", true});
  EXPECT_EQ(y.code, 0);
  const std::string both = read_text(d / "b");
  EXPECT_NE(both.find("out\n"), std::string::npos) << both;
  EXPECT_NE(both.find("err\n"), std::string::npos) << both;
}

TEST(Runner, MissingProgramExits127WithItsName) {
  const fs::path d = test::temp_dir("runner-missing");
  const plan::Exit x = plan::run_local({{"/no/such/program"}, d / "o", d / "e"});
  EXPECT_EQ(x.code, 127);
  EXPECT_NE(read_text(d / "e").find("/no/such/program"), std::string::npos);
}

TEST(Runner, KilledPastItsLimitWithItsChildren) {
  const fs::path d = test::temp_dir("runner-limit");
  // a child of the child holds the output open: the whole group goes
  const plan::Exit x = plan::run_local({{"sh", "-c", "sleep 30 & sleep 30"}, d / "o", d / "e", true, 0.5});
  EXPECT_TRUE(x.killed);
  EXPECT_EQ(x.code, -1);
  EXPECT_GE(x.wall_s, 0.5);
  EXPECT_LT(x.wall_s, 20.);
}

TEST(Runner, AStalledRunIsHungAProgressingOneIsNot) {
  const fs::path d = test::temp_dir("runner-stall");
  // writes a line every 0.2 s for 2 s: progress, so a 1 s stall limit lets it finish
  const plan::Exit ok = plan::run_local(
      {{"sh", "-c", "for i in 1 2 3 4 5 6 7 8 9 10; do echo step $i >&2; sleep 0.2; done"}, d / "o", d / "e", false,
       60., 1.});
  EXPECT_EQ(ok.code, 0);
  EXPECT_FALSE(ok.killed);
  EXPECT_FALSE(ok.stalled);
  EXPECT_GE(ok.wall_s, 1.9);
  // one line, then silence: killed as stalled after about 1 s, long before its 60 s limit
  const plan::Exit hung =
      plan::run_local({{"sh", "-c", "echo start; sleep 30"}, d / "o2", d / "e2", false, 60., 1.});
  EXPECT_TRUE(hung.killed);
  EXPECT_TRUE(hung.stalled);
  EXPECT_LT(hung.wall_s, 20.);
}

TEST(Runner, LauncherNames) {
  EXPECT_EQ(plan::launcher_kind("local"), plan::Launcher::Kind::local);
  EXPECT_EQ(plan::launcher_kind("slurm"), plan::Launcher::Kind::slurm);
  EXPECT_THROW((void)plan::launcher_kind("pbs"), std::invalid_argument);
}

// Without a Slurm controller sbatch refuses the job: the runner says so with
// sbatch's own message instead of passing it off as the run's exit status.
TEST(Runner, RefusedSubmissionIsAnError) {
  const fs::path d = test::temp_dir("runner-slurm");
  write(d / "slurm.conf", "ClusterName=none\nSlurmctldHost=localhost\nSlurmctldPort=1\n");
  ::setenv("SLURM_CONF", (d / "slurm.conf").c_str(), 1);
  plan::Launcher how;
  how.kind = plan::Launcher::Kind::slurm;
  const plan::Launch l{{"true"}, d / "o", d / "e", false, 30.};
  try {
    (void)plan::run(l, how);
    ADD_FAILURE() << "no error from a refused submission";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sbatch"), std::string::npos) << e.what();
  }
  ::unsetenv("SLURM_CONF");
}

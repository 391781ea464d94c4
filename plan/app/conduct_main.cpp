/// \file conduct_main.cpp
/// \brief `conduct SCENE --out DIR --root ROOT --build BUILD [--quick] [--np N] [--rerun] [--sph-only]
///        [--launcher local|slurm] [--slurm-arg ARG]... [--since EPOCH]`:
///        the main job's work on one scene. It runs the SPH and the OpenFOAM
///        case (and, for a run that reaches the short term, each again with
///        v0 x 1.01), keeps a run whose complete output was made from the
///        same scene text and overrides, then writes the scene's tables and
///        figures with compare. `./Allrun` calls it once per scene.
///        Exit codes: impact/scene/exit_codes.hpp.
#include <fmt/format.h>
#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "impact/plan/run.hpp"
#include "impact/plan/runner.hpp"
#include "impact/scene/exit_codes.hpp"
#include "impact/scene/scene.hpp"

namespace fs = std::filesystem;
using namespace impact;

namespace {

std::time_t g_since = 0;

/// "== [  12s] what" on standard error: a stage and the time since the job began.
void stage(const std::string& what) {
  std::fprintf(stderr, "\n== [%4lds] %s\n", static_cast<long>(std::time(nullptr) - g_since), what.c_str());
  std::fflush(stderr);
}

/// The last n lines of a file.
std::string tail(const fs::path& file, std::size_t n) {
  std::ifstream f(file);
  std::deque<std::string> lines;
  for (std::string l; std::getline(f, l);) {
    lines.push_back(l);
    if (lines.size() > n) lines.pop_front();
  }
  std::string o;
  for (const auto& l : lines) o += l + "\n";
  return o;
}

/// The first line of a file that starts with `prefix` (empty: the first line).
std::string first_line(const fs::path& file, const std::string& prefix) {
  std::ifstream f(file);
  for (std::string l; std::getline(f, l);)
    if (l.starts_with(prefix)) return l;
  return {};
}

struct StageFailed {
  std::string stage;
  fs::path log;
};

/// Runs `l`, a stage of the job, where `how` says; throws StageFailed naming the stage and its log.
void must_run(const plan::Launch& l, const std::string& name, const fs::path& log, const plan::Launcher& how = {}) {
  const plan::Exit x = plan::run(l, how);
  if (x.code != kExitOk) throw StageFailed{name, log};
}

struct Options {
  fs::path scene, out, root, build;
  bool quick = false, rerun = false, sph_only = false;
  int np = 0;               ///< OpenFOAM ranks; 0: by the mesh (schedule)
  plan::Launcher launcher;  ///< where the solvers run (compare runs here)
};

int cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  return ::sched_getaffinity(0, sizeof set, &set) == 0 ? std::max(1, CPU_COUNT(&set))
                                                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// The scene's schedule on the cores this process may use: the OpenFOAM
/// case's square cells decide its ranks unless --np says.
plan::Schedule schedule(const scene::Scene& s, const Options& o) {
  // the square cells (an incompressible case's graded rows above them are few)
  const double cells = (s.geometry.L / s.foam.cell) * (std::min(s.geometry.height, s.foam_square_top()) / s.foam.cell);
  return plan::schedule(cells, o.np, o.sph_only, cores());
}

/// Runs `beside` on a thread of its own while `here` runs on this one, and
/// rethrows a failure of either once both have ended (this one's first).
/// With `stop_other`, a failure stops the other's run (plan::interrupt).
template <class Beside, class Here>
void side_by_side(const Beside& beside, const Here& here, bool stop_other) {
  std::exception_ptr failed;
  {
    std::jthread t([&] {
      try {
        beside();
      } catch (...) {
        failed = std::current_exception();
        if (stop_other) plan::interrupt();
      }
    });
    try {
      here();
    } catch (...) {
      if (stop_other) plan::interrupt();
      throw;
    }
  }
  if (failed) std::rethrow_exception(failed);
}

/// One solver run of the scene: kept when up to date, made otherwise.
void solver_run(const plan::RunSpec& r, const plan::Tools& tools, const Options& o, const std::string& name,
                const std::string& label, const fs::path& log_out, const fs::path& log_err) {
  const std::string st = plan::stamp(r);
  if (!o.rerun && plan::up_to_date(r, st)) {
    stage(name + ": " + label + " complete, kept (" + r.output.string() + ")");
    return;
  }
  if (!o.rerun && fs::exists(r.output)) stage(name + ": " + label + " out of date or incomplete, run again");
  if (r.solver == plan::Solver::foam) {
    fs::remove_all(r.output);  // the case's Allrun makes its folder anew
    stage(name + ": " + label + " (" + std::to_string(tools.np) + " rank(s)); log " + log_out.string());
  } else {
    fs::create_directories(r.dir);
    plan::clear_stamp(r);
    stage(name + ": " + label);
  }
  must_run({plan::command(r, tools), log_out, log_err, true}, name + ": " + label, log_err,
           plan::resources(r, tools, o.launcher));
  plan::write_stamp(r, st);
}

int conduct(const Options& o) {
  const std::string name = o.scene.stem().string();
  const scene::Scene as_written = scene::load(o.scene, {}, name);
  const std::vector<std::string> sets = o.quick ? as_written.quick_overrides() : std::vector<std::string>{};
  const scene::Scene s = o.quick ? scene::load(o.scene, sets, name) : as_written;
  if (!o.sph_only)
    if (const std::string why = s.foam_refusal(); !why.empty()) throw scene::SceneError(why + " (--sph-only runs the SPH alone)");
  const fs::path dir = o.out / name;
  fs::create_directories(dir);
  const plan::Schedule sc = schedule(s, o);
  const plan::Tools tools{o.build / "sph" / "sph", o.root / "foam_case" / "Allrun", sc.np};
  const bool repro = s.reaches_short_term();
  std::vector<std::string> repro_sets = sets;
  repro_sets.push_back(s.repro_override());

  std::vector<std::string> compare_args;
  std::vector<std::string> summary;
  const auto sph = [&](const std::string& sub, const std::vector<std::string>& with, const std::string& label) {
    const fs::path d = dir / sub;
    fs::create_directories(d);
    plan::RunSpec r{plan::Solver::sph, o.scene, with, d, d / (name + ".h5")};
    r.threads = sc.sph_threads;
    solver_run(r, tools, o, name,
               sc.side_by_side ? fmt::format("{} ({} thread(s), beside the OpenFOAM runs)", label, sc.sph_threads) : label,
               d / "summary.txt", d / "log.sph");
    return r.output;
  };
  const auto foam = [&](const std::string& sub, const std::vector<std::string>& with, const std::string& label) {
    const fs::path d = dir / sub;
    const plan::RunSpec r{plan::Solver::foam, o.scene, with, d, d};
    const fs::path log = dir / (sub + ".log");
    solver_run(r, tools, o, name, label, log, log);
    return d;
  };
  // Each solver's runs in turn; the two solvers side by side where the schedule says.
  fs::path h5, h5_repro, c, c_repro;
  const auto sph_runs = [&] {
    h5 = sph("sph", sets, "SPH run");
    if (repro) h5_repro = sph("sph-repro", repro_sets, "SPH run with v0 x 1.01");
  };
  const auto foam_runs = [&] {
    c = foam("foam", sets, "OpenFOAM run");
    if (repro) c_repro = foam("foam-repro", repro_sets, "OpenFOAM run with v0 x 1.01");
  };
  if (sc.side_by_side) {
    side_by_side(foam_runs, sph_runs, true);  // one failed run stops the job's other
  } else {
    sph_runs();
    if (!o.sph_only) foam_runs();
  }
  {
    const std::string ct = first_line(dir / "sph" / "summary.txt", "CT");
    summary.push_back(fmt::format("{:<22} SPH       {}", name, ct.empty() ? "(CT in the run file)" : ct));
  }
  compare_args.insert(compare_args.end(), {"--sph", h5.string()});
  if (repro) compare_args.insert(compare_args.end(), {"--sph-repro", h5_repro.string()});
  if (!o.sph_only) {
    summary.push_back(fmt::format("{:<22} OpenFOAM  {}", name, first_line(c / "COMPLETE", "")));
    compare_args.insert(compare_args.end(), {"--foam", c.string()});
    if (repro) compare_args.insert(compare_args.end(), {"--foam-repro", c_repro.string()});
  }

  stage(name + ": tables and figures");
  const fs::path compare = o.build / "compare" / "compare";
  std::vector<std::string> with_sets;
  for (const auto& x : sets) with_sets.insert(with_sets.end(), {"--set", x});
  std::vector<std::string> report{compare.string(), "report", o.scene.string()};
  report.insert(report.end(), with_sets.begin(), with_sets.end());
  report.insert(report.end(), compare_args.begin(), compare_args.end());
  report.insert(report.end(), {"--data", (o.root / "data").string(), "--out", dir.string()});
  const fs::path log = dir / "log.compare";
  if (s.regime() == scene::Regime::acoustic) {
    // the SPH run's metrics beside the tables: each takes one core
    std::vector<std::string> metrics{compare.string(), "metrics", o.scene.string()};
    metrics.insert(metrics.end(), with_sets.begin(), with_sets.end());
    metrics.insert(metrics.end(), {"--sph", h5.string()});
    const fs::path mlog = dir / "log.metrics";
    side_by_side([&] { must_run({metrics, dir / "sph_metrics.txt", mlog}, name + ": compare metrics", mlog); },
                 [&] { must_run({report, log, log}, name + ": compare", log); }, false);
  } else {
    must_run({report, log, log}, name + ": compare", log);
  }
  for (const auto& l : summary) std::printf("%s\n", l.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The main job's work on one scene: both solvers' runs, kept when up to date, then the tables.",
               "conduct"};
  Options o;
  long since = 0;
  app.add_option("SCENE", o.scene, "The scene file (TOML)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", o.out, "Results folder: the scene's runs and tables go to DIR/<scene>/")->required();
  app.add_option("--root", o.root, "The suite's source folder (foam_case/, data/)")->required()->check(CLI::ExistingDirectory);
  app.add_option("--build", o.build, "The build folder (sph/sph, compare/compare)")->required()->check(CLI::ExistingDirectory);
  app.add_flag("--quick", o.quick, "Coarse resolutions (Scene::quick_overrides)");
  app.add_option("--np", o.np, "MPI ranks of the OpenFOAM runs (default: by the mesh, and the SPH runs beside them where they leave cores free)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--rerun", o.rerun, "Run again even where a complete, up-to-date run is present");
  app.add_flag("--sph-only", o.sph_only, "Skip the OpenFOAM runs");
  std::string launcher = "local";
  app.add_option("--launcher", launcher, "Where the solvers run: local or slurm (one sbatch job per run)")
      ->check(CLI::IsMember({"local", "slurm"}));
  app.add_option("--slurm-arg", o.launcher.extra, "A further sbatch option for every job; repeatable")
      ->allow_extra_args(false);
  app.add_option("--since", since, "Start of the job (seconds since the epoch) for the stage lines' clock");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  o.launcher.kind = plan::launcher_kind(launcher);
  g_since = since > 0 ? static_cast<std::time_t>(since) : std::time(nullptr);
  o.out = fs::absolute(o.out);
  plan::catch_interrupts();
  try {
    return conduct(o);
  } catch (const StageFailed& f) {
    std::fprintf(stderr, "Allrun: stage '%s' failed; see %s\n%s", f.stage.c_str(), f.log.c_str(),
                 tail(f.log, 20).c_str());
    return kExitFailed;
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "Allrun: %s\n", e.what());
    return kExitBadScene;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "Allrun: %s\n", e.what());
    return kExitFailed;
  }
}

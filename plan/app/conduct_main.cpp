/// \file conduct_main.cpp
/// \brief `conduct SCENE... --out DIR --root ROOT --build BUILD [--quick] [--np N] [--rerun] [--sph-only]
///        [--launcher local|slurm] [--slurm-arg ARG]... [--since EPOCH]`:
///        the main job's work on its scenes. For each scene it runs the SPH
///        and the OpenFOAM case (and, for a run that reaches the short term,
///        each again with v0 x 1.01), keeps a run whose complete output was
///        made from the same scene text and overrides, then writes the
///        scene's tables and figures with compare. The runs and tables of
///        every scene are jobs of one pool on the machine's cores
///        (impact/plan/pool.hpp), so a scene's runs start while the
///        previous scene's last run ends. `./Allrun` calls it once.
///        Exit codes: impact/scene/exit_codes.hpp.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "impact/plan/pool.hpp"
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
  std::vector<fs::path> scenes;
  fs::path out, root, build;
  bool quick = false, rerun = false, sph_only = false;
  int np = 0;               ///< OpenFOAM ranks; 0: by the mesh (schedule)
  plan::Launcher launcher;  ///< where the solvers run (compare runs here)
};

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

/// One scene's work: its runs, then its tables and figures, as jobs of the
/// pool; what the runs made, for the tables and the summary.
class SceneWork {
 public:
  SceneWork(const fs::path& scene, const Options& o, int cores)
      : o_(o), scene_(scene), name_(scene.stem().string()) {
    const scene::Scene as_written = scene::load(scene, {}, name_);
    sets_ = o.quick ? as_written.quick_overrides() : std::vector<std::string>{};
    s_ = o.quick ? scene::load(scene, sets_, name_) : as_written;
    if (!o.sph_only)
      if (const std::string why = s_.foam_refusal(); !why.empty())
        throw scene::SceneError(name_ + ": " + why + " (--sph-only runs the SPH alone)");
    dir_ = o.out / name_;
    // the square cells (an incompressible case's graded rows above them are few)
    const double cells =
        (s_.geometry.L / s_.foam.cell) * (std::min(s_.geometry.height, s_.foam_square_top()) / s_.foam.cell);
    sc_ = plan::schedule(cells, o.np, o.sph_only, cores);
    tools_ = {o.build / "sph" / "sph", o.root / "foam_case" / "Allrun", sc_.np};
    cores_ = cores;
    repro_ = s_.reaches_short_term();
    repro_sets_ = sets_;
    repro_sets_.push_back(s_.repro_override());
  }

  /// Appends the scene's jobs: the OpenFOAM runs and the SPH runs (each
  /// with v0 x 1.01 where the scene reaches the short term), then the
  /// tables and figures once they have ended.
  void add_jobs(std::vector<plan::Job>& jobs) {
    std::vector<std::size_t> runs;
    const auto add = [&](int cores, std::function<void()> work) {
      runs.push_back(jobs.size());
      jobs.push_back({cores, {}, std::move(work)});
    };
    fs::create_directories(dir_);
    const int sph_cores = sc_.side_by_side ? sc_.sph_threads : cores_;
    if (!o_.sph_only) add(sc_.np, [this] { c_ = foam("foam", sets_, "OpenFOAM run"); });
    add(sph_cores, [this] { h5_ = sph("sph", sets_, "SPH run"); });
    if (repro_) {
      if (!o_.sph_only)
        add(sc_.np, [this] { c_repro_ = foam("foam-repro", repro_sets_, "OpenFOAM run with v0 x 1.01"); });
      add(sph_cores, [this] { h5_repro_ = sph("sph-repro", repro_sets_, "SPH run with v0 x 1.01"); });
    }
    // the tables and figures, and a paper scene's SPH metrics, one core each
    jobs.push_back({1, runs, [this] { tables(); }});
    if (s_.regime() == scene::Regime::acoustic) jobs.push_back({1, runs, [this] { metrics(); }});
  }

  /// The summary lines: each solver's CT.
  [[nodiscard]] std::vector<std::string> summary() const {
    std::vector<std::string> out;
    const std::string ct = first_line(dir_ / "sph" / "summary.txt", "CT");
    out.push_back(fmt::format("{:<22} SPH       {}", name_, ct.empty() ? "(CT in the run file)" : ct));
    if (!o_.sph_only) out.push_back(fmt::format("{:<22} OpenFOAM  {}", name_, first_line(c_ / "COMPLETE", "")));
    return out;
  }

 private:
  fs::path sph(const std::string& sub, const std::vector<std::string>& with, const std::string& label) {
    const fs::path d = dir_ / sub;
    fs::create_directories(d);
    plan::RunSpec r{plan::Solver::sph, scene_, with, d, d / (name_ + ".h5")};
    r.threads = sc_.sph_threads;
    const std::string shown =
        sc_.side_by_side ? fmt::format("{} ({} thread(s), the cores the OpenFOAM case leaves)", label, sc_.sph_threads)
                         : label;
    solver_run(r, tools_, o_, name_, shown, d / "summary.txt", d / "log.sph");
    return r.output;
  }

  fs::path foam(const std::string& sub, const std::vector<std::string>& with, const std::string& label) {
    const fs::path d = dir_ / sub;
    const plan::RunSpec r{plan::Solver::foam, scene_, with, d, d};
    const fs::path log = dir_ / (sub + ".log");
    solver_run(r, tools_, o_, name_, label, log, log);
    return d;
  }

  /// compare's arguments for the scene with the overrides, and the runs.
  [[nodiscard]] std::vector<std::string> compare(const std::string& what, bool every_run) const {
    std::vector<std::string> argv{(o_.build / "compare" / "compare").string(), what, scene_.string()};
    for (const auto& x : sets_) argv.insert(argv.end(), {"--set", x});
    argv.insert(argv.end(), {"--sph", h5_.string()});
    if (!every_run) return argv;
    if (repro_) argv.insert(argv.end(), {"--sph-repro", h5_repro_.string()});
    if (!o_.sph_only) {
      argv.insert(argv.end(), {"--foam", c_.string()});
      if (repro_) argv.insert(argv.end(), {"--foam-repro", c_repro_.string()});
    }
    return argv;
  }

  void tables() {
    stage(name_ + ": tables and figures");
    std::vector<std::string> report = compare("report", true);
    report.insert(report.end(), {"--data", (o_.root / "data").string(), "--out", dir_.string()});
    const fs::path log = dir_ / "log.compare";
    must_run({report, log, log}, name_ + ": compare", log);
  }

  void metrics() {
    const fs::path log = dir_ / "log.metrics";
    must_run({compare("metrics", false), dir_ / "sph_metrics.txt", log}, name_ + ": compare metrics", log);
  }

  const Options& o_;
  fs::path scene_;
  std::string name_;
  scene::Scene s_;
  std::vector<std::string> sets_, repro_sets_;
  fs::path dir_;
  plan::Schedule sc_;
  plan::Tools tools_;
  int cores_ = 1;
  bool repro_ = false;
  fs::path h5_, h5_repro_, c_, c_repro_;  // what the runs made
};

int conduct(const Options& o) {
  const int n = plan::machine_cores();
  // every scene read and checked before anything runs
  std::vector<std::unique_ptr<SceneWork>> work;
  for (const fs::path& scene : o.scenes) work.push_back(std::make_unique<SceneWork>(scene, o, n));
  std::vector<plan::Job> jobs;
  for (auto& w : work) w->add_jobs(jobs);
  plan::run_pool(jobs, n);
  for (const auto& w : work)
    for (const auto& l : w->summary()) std::printf("%s\n", l.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The main job's work on its scenes: both solvers' runs, kept when up to date, then the tables.",
               "conduct"};
  Options o;
  long since = 0;
  app.add_option("SCENE", o.scenes, "The scene files (TOML)")->required()->check(CLI::ExistingFile);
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

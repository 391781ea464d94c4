/// \file sph_main.cpp
/// \brief `sph run SCENE [--out DIR] [--end T] [--name NAME] [--quiet] [--set table.key=value]...`,
///        `sph --version`. Exit codes: impact/scene/exit_codes.hpp.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "impact/scene/exit_codes.hpp"
#include "impact/scene/scene.hpp"
#include "impact/sph/run.hpp"
#include "impact/sph/version.hpp"

namespace {

/// A command-line error: the message, where to find the usage, exit 2.
int usage_error(const CLI::App& app, const std::string& message) {
  std::string command = app.get_name();
  for (const CLI::App* a = &app; !a->get_subcommands().empty();) {
    a = a->get_subcommands().front();
    command += " " + a->get_name();
  }
  std::fprintf(stderr, "sph: %s\nRun '%s --help' for usage.\n", message.c_str(), command.c_str());
  return impact::kExitUsage;
}

/// The --end value as a positive, finite time in decimal notation up to the
/// scene's limit of [run] end_time (1e3 s), or nothing.
std::optional<double> positive_time(const std::string& v) {
  if (v.find_first_not_of("0123456789.eE+-") != std::string::npos) return std::nullopt;
  char* e = nullptr;
  const double t = std::strtod(v.c_str(), &e);
  if (e == v.c_str() || *e || !(t > 0.) || !(t <= 1e3)) return std::nullopt;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace impact;
  CLI::App app{"The weakly compressible SPH solver of the water-impact scenes.", "sph"};
  app.set_version_flag("--version", std::string("sph ") + sph::kVersion, "Print the version and exit");
  app.require_subcommand(1, 1);

  std::string scene_path, name, end;
  std::vector<std::string> overrides;
  sph::RunOptions opt;
  bool quiet = false;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scene and write its run file");
  run_cmd->footer(
      "Runs the scene with the weakly compressible SPH solver and writes\n"
      "DIR/NAME.h5 (NAME defaults to the scene file's stem) and DIR/NAME.xmf.\n"
      "--set overrides one scene key, e.g. --set sph.d0=0.01 --set sph.boundary='\"paper\"'.");
  run_cmd->add_option("SCENE", scene_path, "The scene file (TOML)")->required()->type_name("SCENE.toml");
  std::string out_dir = opt.out_dir.string();
  run_cmd->add_option("--out", out_dir, "Folder of the run file (default: the current folder)")
      ->type_name("DIR")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  CLI::Option* end_opt = run_cmd->add_option("--end", end, "End time [s], instead of the scene's [run] end_time")
                             ->type_name("T")
                             ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  run_cmd->add_option("--name", name, "Name of the run and its files (default: the scene file's stem)")
      ->type_name("NAME")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  run_cmd->add_flag("--quiet", quiet, "No progress lines on stderr");
  int threads = 0;
  CLI::Option* threads_opt =
      run_cmd->add_option("--threads", threads, "OpenMP threads, instead of the scene's [sph] threads (the results do not depend on them)")
          ->type_name("N")
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  run_cmd->add_option("--set", overrides, "Override one scene key (value in TOML syntax); repeatable")
      ->type_name("table.key=value")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run_cmd->allow_extras();  // left-over arguments are reported below, by name

  // Stage 1: options.
  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "run")
    return usage_error(app, std::string("unknown command '") + argv[1] + "'");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ArgumentMismatch& e) {  // "--out: 1 required DIR missing"
    const std::string m = e.what();
    return usage_error(app, m.ends_with(" missing") ? m.substr(0, m.find(':')) + " needs a value" : m);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {  // --help, --version
      (void)app.exit(e);
      return kExitOk;
    }
    return usage_error(app, e.what());
  }
  if (const auto rest = app.remaining(true); !rest.empty()) {
    const std::string& a = rest.front();
    return usage_error(app, (a.size() > 1 && a[0] == '-' ? "unknown option '" : "unexpected argument '") + a + "'");
  }
  if (end_opt->count() > 0) {
    opt.end_time = positive_time(end);
    if (!opt.end_time) return usage_error(app, "--end " + end + ": expected a positive time in seconds, at most 1e3");
  }
  for (const std::string& o : overrides) {
    try {
      (void)scene::apply_overrides("", "--set", {o});  // the form and the TOML value only
    } catch (const scene::SceneError& e) {
      return usage_error(app, e.what());
    }
  }
  if (threads_opt->count() > 0) {
    if (threads < 1 || threads > 1024) return usage_error(app, "--threads " + std::to_string(threads) + ": expected 1 to 1024");
    opt.threads = threads;
  }
  opt.out_dir = out_dir;
  opt.progress = !quiet;

  try {
    // Stage 2: scene.
    const scene::Scene s = scene::load(scene_path, overrides, name);
    std::fprintf(stderr,
                 "sph %s: %d x %d fluid particles, d0 %.4g m, c0 %.0f m/s, boundary %s, front %s, "
                 "to ST %.3g s\n",
                 s.name.c_str(), s.fluid_nx(), s.fluid_ny(), s.sph.d0, s.fluid.c0,
                 scene::to_string(s.sph.boundary), scene::to_string(s.sph.front),
                 opt.end_time.value_or(s.run.end_time));
    // Stages 3-5: particles, solver, run, outputs.
    const sph::RunSummary r = sph::run(s, opt);
    std::printf("run file   %s\n", r.file.string().c_str());
    std::printf("particles  %zu fluid, %zu boundary, %ld removed for leaving the domain box\n", r.n_fluid,
                r.n_boundary, r.removed);
    std::printf("steps      %ld to ST %.6g s\n", r.steps, r.end_time);
    std::printf("CT         %.2f s on %d thread%s (%.1f ns per particle-step, %.3g pair interactions/s)\n", r.ct_s,
                r.threads, r.threads == 1 ? "" : "s",
                1e9 * r.ct_s / (static_cast<double>(r.steps) * static_cast<double>(r.n_fluid + r.n_boundary)),
                static_cast<double>(r.pairs) / r.ct_s);
    if (s.p_J() > 0.)
      std::printf("field peak %.4g Pa = %.4f p_J at ST %.4g s, (x, y) = (%.4f, %.4f) m\n", r.peak.p,
                  r.peak.p / s.p_J(), r.peak_time, r.peak.x, r.peak.y);
    else
      std::printf("field peak %.4g Pa at ST %.4g s, (x, y) = (%.4f, %.4f) m\n", r.peak.p, r.peak_time, r.peak.x, r.peak.y);
    std::printf("Mach       %.4f at ST %.4g s; |rho/rho0 - 1| up to %.3g %% at ST %.4g s (c0 %g m/s%s)\n", r.mach,
                r.mach_time, 100. * r.drho, r.drho_time, s.fluid.c0,
                s.physics.compressible ? "" : ", artificial");
    if (s.physics.inflow)
      std::printf("inflow     %ld particles, %.6g kg/m, %.6g J/m (flow work across x = 0 included)\n", r.inflow.particles,
                  r.inflow.mass, r.inflow.energy);
    if (!r.warnings.empty()) std::printf("warnings   %s", r.warnings.c_str());
    return kExitOk;
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "sph: scene error: %s\n", e.what());
    return kExitBadScene;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sph: error: %s\n", e.what());
    return kExitFailed;
  }
}

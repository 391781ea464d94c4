/// \file compare_main.cpp
/// \brief The `compare` command:
///   compare [report] SCENE [--set table.key=value]... [--sph RUN.h5] [--foam CASE]
///           [--sph-repro RUN.h5] [--foam-repro CASE] [--data DIR] --out DIR [--no-figures]
///   compare check --tolerances FILE DIR...
///   compare summary SCENE_DIR... --out DIR [--targets FILE.toml]
///   compare metrics SCENE [--set table.key=value]... --sph RUN.h5
/// Exit codes: impact/scene/exit_codes.hpp.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "impact/compare/check.hpp"
#include "impact/compare/experiment.hpp"
#include "impact/compare/figures.hpp"
#include "impact/compare/foam_reader.hpp"
#include "impact/compare/record.hpp"
#include "impact/compare/reference.hpp"
#include "impact/compare/summary.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/exit_codes.hpp"
#include "impact/scene/scene.hpp"

namespace {

/// What the subcommands take from the command line.
struct Options {
  std::string scene, sph, foam, sph_repro, foam_repro, out, tolerances, targets, data;
  std::vector<std::string> sets, dirs;
  bool no_figures = false;
};

int report(const Options& o) {
  using namespace impact;
  scene::Scene s = scene::load(o.scene, o.sets);
  std::optional<compare::Record> rs, rf;
  if (!o.sph.empty()) rs = compare::read_sph(o.sph);
  if (!o.foam.empty()) rf = compare::read_foam(o.foam);
  for (const auto* r : {&rs, &rf})
    if (*r)
      for (const auto& w : (*r)->warnings) std::fprintf(stderr, "compare: warning: %s\n", w.c_str());
  compare::Inputs in = compare::make_inputs(std::move(s), o.scene, std::move(rs), std::move(rf));
  if (!o.sph_repro.empty()) in.sph_repro = compare::read_sph(o.sph_repro);
  if (!o.foam_repro.empty()) in.foam_repro = compare::read_foam(o.foam_repro);
  if (const auto e = in.scene.experiment.name; e != scene::ExperimentName::none) {
    if (o.data.empty())
      throw compare::ReadError(o.scene + ": [experiment] name = \"" + scene::to_string(e) +
                               "\": its measurements need --data DIR (the repository's data/)");
    in.experiment = compare::read_experiment(e, o.data);
  }
  const compare::Tables t = compare::make_tables(in);
  compare::write_tables(in, t, o.out);
  std::printf("compare: tables of %s written to %s\n", in.scene.name.c_str(), o.out.c_str());
  if (!o.no_figures) {
    for (const auto& png : compare::write_figures(in, t, o.out)) std::printf("compare: figure %s\n", png.c_str());
  }
  return impact::kExitOk;
}

int check(const Options& o) {
  using namespace impact;
  const auto results = compare::check(o.tolerances, {o.dirs.begin(), o.dirs.end()});
  int failed = 0;
  for (const auto& r : results) {
    std::printf("%s %s = %.4g (tolerance %.4g)\n", r.pass ? "ok  " : "FAIL", r.what.c_str(), r.value, r.limit);
    failed += !r.pass;
  }
  std::printf("compare check: %zu comparisons, %d outside tolerance (%s)\n", results.size(), failed,
              o.tolerances.c_str());
  return failed ? kExitFailed : kExitOk;
}

int summary(const Options& o) {
  impact::compare::write_summary({o.dirs.begin(), o.dirs.end()}, o.out, o.targets);
  std::printf("compare: %s/REPORT.md written from %zu scene(s)\n", o.out.c_str(), o.dirs.size());
  return impact::kExitOk;
}

/// The SPH run's figures as text: the field peak and the bed-probe windows
/// as the tables define them, and the sliding noise ahead of the front.
int metrics(const Options& o) {
  using namespace impact;
  scene::Scene sc = scene::load(o.scene, o.sets);  // the scene first, as in report
  compare::Record rec = compare::read_sph(o.sph);
  const compare::Inputs in = compare::make_inputs(std::move(sc), o.scene, std::move(rec), std::nullopt);
  const compare::Tables t = compare::make_tables(in);
  const scene::Scene& s = in.scene;
  const compare::Record& r = *in.sph;
  const double pJ = s.p_J();
  const auto shock = compare::tait_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0, s.fluid.gamma);
  std::printf("run        %s (%s)\n", r.source.c_str(), r.settings.c_str());
  std::printf("CT         %.2f s, %ld steps\n", r.ct_s, r.steps);
  std::printf("p_J        %.4g Pa; Tait plateau %.4g Pa (%+.2f %%)\n", pJ, shock.p, 100. * (shock.p / pJ - 1.));
  for (const auto& row : t.very_short) {
    if (row.solver != "sph") continue;
    std::printf("peak       ST %.1e s: %.4g Pa = %.4f p_J at (%.4f, %.4f)\n", row.st, row.peak_pa, row.peak_pa / pJ,
                compare::at(r.t, r.p_max_x, row.st), compare::at(r.t, r.p_max_y, row.st));
  }
  const auto peak = std::max_element(r.p_max.begin(), r.p_max.end());
  if (peak != r.p_max.end())
    std::printf("peak       max over the run: %.4f p_J at ST %.4g s\n", *peak / pJ, r.t[peak - r.p_max.begin()]);
  std::printf("bed probe  y = %.3f m:", r.heights.at(0));
  for (const auto& w : t.wall_agreement)
    std::printf(" %s (%.3g-%.3g ms) RMS %.2f %% (peak %.2f %%);", w.window.c_str(), 1e3 * w.t0, 1e3 * w.t1,
                100. * w.rms_rel, 100. * w.peak_rel);
  std::printf("\n");
  for (const auto& sn : r.snapshots) {
    const double xf = s.geometry.L - 1.05 * s.fluid.c0 * sn.t - 0.1;  // ahead of the smeared front
    double mx = 0., s2 = 0.;
    int n = 0;
    for (std::size_t i = 0; i < sn.x.size(); ++i) {
      if (sn.type[i] != 0 || sn.x[i] < 0.5 || sn.x[i] > xf) continue;
      const double d = sn.p[i] - s.hydrostatic(sn.y[i]);
      mx = std::max(mx, std::abs(d));
      s2 += d * d;
      ++n;
    }
    if (n) std::printf("noise      ST %.1e s, 0.5 < x < %.2f m: max %.3f %% p_J, RMS %.3f %% p_J (%d particles)\n",
                       sn.t, xf, 100. * mx / pJ, 100. * std::sqrt(s2 / n) / pJ, n);
  }
  return kExitOk;
}

/// A command-line error: the message, where to find the usage, exit 2.
int usage_error(const CLI::App& app, const std::string& message) {
  std::string command = app.get_name();
  for (const CLI::App* a = &app; !a->get_subcommands().empty();) {
    a = a->get_subcommands().front();
    command += " " + a->get_name();
  }
  std::fprintf(stderr, "compare: %s\nRun '%s --help' for usage.\n", message.c_str(), command.c_str());
  return impact::kExitUsage;
}

/// --set table.key=value, repeatable.
void add_set(CLI::App* cmd, Options& o) {
  cmd->add_option("--set", o.sets, "Override one scene key (value in TOML syntax), as for the runs; repeatable")
      ->type_name("table.key=value")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace impact;
  CLI::App app{"Tables, figures and checks of the water-impact runs beside the analytic references.", "compare"};
  app.footer("compare SCENE.toml ... is short for compare report SCENE.toml ...");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // the last --out etc. counts
  app.require_subcommand(1, 1);
  Options o;

  CLI::App* report_cmd =
      app.add_subcommand("report", "Tables (CSV, Markdown) and figures of one scene's runs beside the references");
  report_cmd->add_option("SCENE", o.scene, "The scene file (TOML)")->required()->type_name("SCENE.toml");
  add_set(report_cmd, o);
  report_cmd->add_option("--sph", o.sph, "The SPH run file")->type_name("RUN.h5");
  report_cmd->add_option("--foam", o.foam, "The OpenFOAM case folder")->type_name("CASE_DIR");
  report_cmd->add_option("--sph-repro", o.sph_repro, "The SPH run repeated with v0 x 1.01 (short-term repro_rel)")
      ->type_name("RUN.h5");
  report_cmd->add_option("--foam-repro", o.foam_repro, "The OpenFOAM run repeated with v0 x 1.01")
      ->type_name("CASE_DIR");
  report_cmd->add_option("--data", o.data, "The experiments' data (the repository's data/), for a scene with [experiment]")
      ->type_name("DIR");
  report_cmd->add_option("--out", o.out, "Folder of the tables and figures")->required()->type_name("DIR");
  report_cmd->add_flag("--no-figures", o.no_figures, "Tables only");
  report_cmd->footer("Either --sph or --foam may be left out.");

  CLI::App* check_cmd = app.add_subcommand(
      "check", "The tables in each results DIR against the tolerances; exit 1 naming each row outside");
  check_cmd->add_option("--tolerances", o.tolerances, "The tolerance file")->required()->type_name("FILE.toml");
  check_cmd->add_option("DIR", o.dirs, "Results folders written by report")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

  CLI::App* summary_cmd =
      app.add_subcommand("summary", "DIR/REPORT.md and the combined tables from the scene folders report wrote");
  summary_cmd->add_option("SCENE_DIR", o.dirs, "Scene folders written by report")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  summary_cmd->add_option("--out", o.out, "Folder of REPORT.md and the combined tables")->required()->type_name("DIR");
  summary_cmd->add_option("--targets", o.targets, "Target file to hold the tables to")->type_name("FILE.toml");

  CLI::App* metrics_cmd = app.add_subcommand("metrics", "The very-short-term figures of one SPH run, as text");
  metrics_cmd->add_option("SCENE", o.scene, "The scene file (TOML)")->required()->type_name("SCENE.toml");
  add_set(metrics_cmd, o);
  metrics_cmd->add_option("--sph", o.sph, "The SPH run file")->required()->type_name("RUN.h5");

  for (CLI::App* cmd : {report_cmd, check_cmd, summary_cmd, metrics_cmd})
    cmd->allow_extras();  // left-over arguments are reported below, by name

  // Stage 1: options.
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(app.help().c_str(), stderr);
    return kExitUsage;
  }
  if (args[0].ends_with(".toml")) args.insert(args.begin(), "report");  // compare SCENE ... is report
  const std::vector<CLI::App*> commands{report_cmd, check_cmd, summary_cmd, metrics_cmd};
  if ((args[0].empty() || args[0][0] != '-') &&
      std::none_of(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->check_name(args[0]); }))
    return usage_error(app, "unknown command '" + args[0] + "'");
  try {
    std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
    app.parse(args);
  } catch (const CLI::ArgumentMismatch& e) {  // "--out: 1 required DIR missing"
    const std::string m = e.what();
    return usage_error(app, m.ends_with(" missing") ? m.substr(0, m.find(':')) + " needs a value" : m);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {  // --help
      (void)app.exit(e);
      return kExitOk;
    }
    return usage_error(app, e.what());
  }
  if (const auto rest = app.remaining(true); !rest.empty()) {
    const std::string& a = rest.front();
    if (a.size() > 1 && a[0] == '-') return usage_error(app, "unknown option " + a);
    if (report_cmd->parsed() || metrics_cmd->parsed())
      return usage_error(app, "one scene file only (got " + o.scene + " and " + a + ")");
    return usage_error(app, "unexpected argument " + a);
  }
  for (const std::string& set : o.sets) {
    try {
      (void)scene::apply_overrides("", "--set", {set});  // the form and the TOML value only
    } catch (const scene::SceneError& e) {
      return usage_error(app, e.what());
    }
  }

  // Stage 2: the subcommand.
  try {
    if (report_cmd->parsed()) return report(o);
    if (check_cmd->parsed()) return check(o);
    if (summary_cmd->parsed()) return summary(o);
    return metrics(o);
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "compare: %s\n", e.what());
    return kExitBadScene;
  } catch (const compare::ReadError& e) {
    std::fprintf(stderr, "compare: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare: %s\n", e.what());
    return kExitFailed;
  }
}

/// \file compare_main.cpp
/// \brief The `compare` command:
///   compare [report] SCENE [--sph RUN.h5] [--foam CASE] --out DIR [--no-figures]
///   compare check --tolerances FILE DIR...
///   compare summary SCENE_DIR... --out DIR [--targets FILE.toml]
///   compare metrics SCENE --sph RUN.h5
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "impact/compare/check.hpp"
#include "impact/compare/figures.hpp"
#include "impact/compare/foam_reader.hpp"
#include "impact/compare/record.hpp"
#include "impact/compare/reference.hpp"
#include "impact/compare/summary.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/scene.hpp"

namespace {

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: compare [report] SCENE.toml [--set table.key=value]... [--sph RUN.h5] [--foam CASE_DIR] --out DIR\n"
               "                      [--no-figures]\n"
               "         tables (CSV, Markdown) and figures of one scene's runs beside the references\n"
               "       compare check --tolerances FILE.toml DIR...\n"
               "         the tables in each results DIR against the tolerances; exit 1 naming each row outside\n"
               "       compare summary SCENE_DIR... --out DIR [--targets FILE.toml]\n"
               "         DIR/REPORT.md and the combined tables from the scene folders report wrote\n"
               "       compare metrics SCENE.toml [--set table.key=value]... --sph RUN.h5\n"
               "         the very-short-term figures of one SPH run, as text\n");
}

/// A subcommand's arguments: options that take a value (repeatable), flags,
/// and the rest in order. Unknown options and missing values are errors.
struct Args {
  std::map<std::string, std::vector<std::string>> values;
  std::set<std::string> flags;
  std::vector<std::string> positional;

  [[nodiscard]] std::string value(const std::string& option) const {
    const auto it = values.find(option);
    return it == values.end() ? std::string() : it->second.back();
  }
  [[nodiscard]] std::vector<std::string> all(const std::string& option) const {
    const auto it = values.find(option);
    return it == values.end() ? std::vector<std::string>() : it->second;
  }
};

Args parse(const std::vector<std::string>& args, std::initializer_list<const char*> with_value,
           std::initializer_list<const char*> flags = {}) {
  Args r;
  auto is = [](std::initializer_list<const char*> names, const std::string& a) {
    for (const char* n : names)
      if (a == n) return true;
    return false;
  };
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (is(with_value, a)) {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      r.values[a].push_back(args[++i]);
    } else if (is(flags, a)) {
      r.flags.insert(a);
    } else if (!a.empty() && a[0] == '-') {
      throw std::invalid_argument("unknown option " + a);
    } else {
      r.positional.push_back(a);
    }
  }
  return r;
}

int report(const std::vector<std::string>& args) {
  using namespace impact;
  const Args a = parse(args, {"--sph", "--foam", "--out", "--set"}, {"--no-figures"});
  if (a.positional.size() > 1)
    throw std::invalid_argument("one scene file only (got " + a.positional[0] + " and " + a.positional[1] + ")");
  const std::string scene_file = a.positional.empty() ? "" : a.positional[0], out = a.value("--out");
  if (scene_file.empty() || out.empty()) {
    usage(stderr);
    return 2;
  }
  scene::Scene s = scene::load(scene_file, a.all("--set"));
  std::optional<compare::Record> rs, rf;
  if (!a.value("--sph").empty()) rs = compare::read_sph(a.value("--sph"));
  if (!a.value("--foam").empty()) rf = compare::read_foam(a.value("--foam"));
  const compare::Inputs in = compare::make_inputs(std::move(s), scene_file, std::move(rs), std::move(rf));
  const compare::Tables t = compare::make_tables(in);
  compare::write_tables(in, t, out);
  std::printf("compare: tables of %s written to %s\n", in.scene.name.c_str(), out.c_str());
  if (!a.flags.count("--no-figures")) {
    for (const auto& png : compare::write_figures(in, t, out)) std::printf("compare: figure %s\n", png.c_str());
  }
  return 0;
}

int check(const std::vector<std::string>& args) {
  using namespace impact;
  const Args a = parse(args, {"--tolerances"});
  const std::string tol = a.value("--tolerances");
  if (tol.empty() || a.positional.empty()) {
    usage(stderr);
    return 2;
  }
  const auto results = compare::check(tol, {a.positional.begin(), a.positional.end()});
  int failed = 0;
  for (const auto& r : results) {
    std::printf("%s %s = %.4g (tolerance %.4g)\n", r.pass ? "ok  " : "FAIL", r.what.c_str(), r.value, r.limit);
    failed += !r.pass;
  }
  std::printf("compare check: %zu comparisons, %d outside tolerance (%s)\n", results.size(), failed, tol.c_str());
  return failed ? 1 : 0;
}

int summary(const std::vector<std::string>& args) {
  const Args a = parse(args, {"--out", "--targets"});
  const std::string out = a.value("--out");
  if (out.empty() || a.positional.empty()) {
    usage(stderr);
    return 2;
  }
  impact::compare::write_summary({a.positional.begin(), a.positional.end()}, out, a.value("--targets"));
  std::printf("compare: %s/REPORT.md written from %zu scene(s)\n", out.c_str(), a.positional.size());
  return 0;
}

/// The SPH run's figures as text: the field peak and the bed-probe windows
/// as the tables define them, and the sliding noise ahead of the front.
int metrics(const std::vector<std::string>& args) {
  using namespace impact;
  const Args a = parse(args, {"--sph", "--set"});
  const std::string sph = a.value("--sph");
  if (a.positional.empty() || sph.empty()) {
    usage(stderr);
    return 2;
  }
  const std::string scene_file = a.positional.back();
  const compare::Inputs in =
      compare::make_inputs(scene::load(scene_file, a.all("--set")), scene_file, compare::read_sph(sph), std::nullopt);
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
      const double ph = s.physics.gravity ? s.fluid.rho0 * s.fluid.g * std::max(0., s.geometry.h0 - sn.y[i]) : 0.;
      const double d = sn.p[i] - ph;
      mx = std::max(mx, std::abs(d));
      s2 += d * d;
      ++n;
    }
    if (n) std::printf("noise      ST %.1e s, 0.5 < x < %.2f m: max %.3f %% p_J, RMS %.3f %% p_J (%d particles)\n",
                       sn.t, xf, 100. * mx / pJ, 100. * std::sqrt(s2 / n) / pJ, n);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    usage(args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  try {
    if (args[0] == "report") return report(args);
    if (args[0].ends_with(".toml")) {  // compare SCENE ... is report
      std::vector<std::string> a{"report"};
      a.insert(a.end(), args.begin(), args.end());
      return report(a);
    }
    if (args[0] == "check") return check(args);
    if (args[0] == "metrics") return metrics(args);
    if (args[0] == "summary") return summary(args);
    std::fprintf(stderr, "compare: unknown command '%s'\n", args[0].c_str());
    usage(stderr);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare: %s\n", e.what());
    return 1;
  }
}

/// \file compare_main.cpp
/// \brief The `compare` command:
///   compare [report] SCENE [--sph RUN.h5] [--foam CASE] --out DIR [--no-figures]
///   compare check --tolerances FILE DIR...
///   compare summary SCENE_DIR... --out DIR [--targets FILE.toml]
///   compare metrics SCENE --sph RUN.h5
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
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

int report(const std::vector<std::string>& args) {
  using namespace impact;
  std::string scene_file, sph, foam, out;
  std::vector<std::string> overrides;
  bool figures = true;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    if (a == "--sph") sph = value();
    else if (a == "--foam") foam = value();
    else if (a == "--out") out = value();
    else if (a == "--set") overrides.push_back(value());
    else if (a == "--no-figures") figures = false;
    else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
    else if (scene_file.empty()) scene_file = a;
    else throw std::invalid_argument("one scene file only (got " + scene_file + " and " + a + ")");
  }
  if (scene_file.empty() || out.empty()) {
    usage(stderr);
    return 2;
  }
  scene::Scene s = scene::load(scene_file, overrides);
  std::optional<compare::Record> rs, rf;
  if (!sph.empty()) rs = compare::read_sph(sph);
  if (!foam.empty()) rf = compare::read_foam(foam);
  const compare::Inputs in = compare::make_inputs(std::move(s), scene_file, std::move(rs), std::move(rf));
  const compare::Tables t = compare::make_tables(in);
  compare::write_tables(in, t, out);
  std::printf("compare: tables of %s written to %s\n", in.scene.name.c_str(), out.c_str());
  if (figures) {
    for (const auto& png : compare::write_figures(in, t, out)) std::printf("compare: figure %s\n", png.c_str());
  }
  return 0;
}

int check(const std::vector<std::string>& args) {
  using namespace impact;
  std::string tol;
  std::vector<std::filesystem::path> dirs;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--tolerances") {
      if (i + 1 >= args.size()) throw std::invalid_argument("--tolerances needs a file");
      tol = args[++i];
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw std::invalid_argument("unknown option " + args[i]);
    } else {
      dirs.emplace_back(args[i]);
    }
  }
  if (tol.empty() || dirs.empty()) {
    usage(stderr);
    return 2;
  }
  const auto results = compare::check(tol, dirs);
  int failed = 0;
  for (const auto& r : results) {
    std::printf("%s %s = %.4g (tolerance %.4g)\n", r.pass ? "ok  " : "FAIL", r.what.c_str(), r.value, r.limit);
    failed += !r.pass;
  }
  std::printf("compare check: %zu comparisons, %d outside tolerance (%s)\n", results.size(), failed, tol.c_str());
  return failed ? 1 : 0;
}

int summary(const std::vector<std::string>& args) {
  std::vector<std::filesystem::path> dirs;
  std::string out, targets;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--out" || args[i] == "--targets") {
      if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " needs a value");
      (args[i] == "--out" ? out : targets) = args[i + 1];
      ++i;
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw std::invalid_argument("unknown option " + args[i]);
    } else {
      dirs.emplace_back(args[i]);
    }
  }
  if (out.empty() || dirs.empty()) {
    usage(stderr);
    return 2;
  }
  impact::compare::write_summary(dirs, out, targets);
  std::printf("compare: %s/REPORT.md written from %zu scene(s)\n", out.c_str(), dirs.size());
  return 0;
}

int metrics(const std::vector<std::string>& args);

}  // namespace

namespace {
int metrics(const std::vector<std::string>& args) {
  using namespace impact;
  std::string scene_file, sph;
  std::vector<std::string> overrides;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if ((a == "--sph" || a == "--set") && i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
    if (a == "--sph") sph = args[++i];
    else if (a == "--set") overrides.push_back(args[++i]);
    else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
    else scene_file = a;
  }
  if (scene_file.empty() || sph.empty()) {
    usage(stderr);
    return 2;
  }
  {
    const scene::Scene s = scene::load(scene_file, overrides);
    const compare::Record r = compare::read_sph(sph);
    const double pJ = compare::joukowsky(s.fluid.rho0, s.fluid.c0, s.geometry.v0);
    const double tA = s.acoustic_time();
    const auto shock = compare::tait_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0, s.fluid.gamma);
    std::printf("run        %s (%s)\n", r.source.c_str(), r.settings.c_str());
    std::printf("CT         %.2f s, %ld steps\n", r.ct_s, r.steps);
    std::printf("p_J        %.4g Pa; Tait plateau %.4g Pa (%+.2f %%)\n", pJ, shock.p,
                100. * (shock.p / pJ - 1.));
    for (double ts : {3e-4, 5e-4}) {
      const double p = compare::at(r.t, r.p_max, ts);
      std::printf("peak       ST %.1e s: %.4g Pa = %.4f p_J at (%.4f, %.4f)\n", ts, p, p / pJ,
                  compare::at(r.t, r.p_max_x, ts), compare::at(r.t, r.p_max_y, ts));
    }
    double pm = -1e300, tm = 0.;
    for (std::size_t i = 0; i < r.t.size(); ++i)
      if (r.p_max[i] > pm) { pm = r.p_max[i]; tm = r.t[i]; }
    std::printf("peak       max over the run: %.4f p_J at ST %.4g s\n", pm / pJ, tm);
    const double yb = r.heights.at(0);
    auto ac = [&](double t) { return compare::acoustic_wall_pressure(yb, t, s.geometry.h0, s.fluid.c0, pJ); };
    const auto pl = compare::window_error(r.t, r.probe[0], ac, 0.1 * tA, 0.9 * tA, pJ);
    const auto rl = compare::window_error(r.t, r.probe[0], ac, 1.05 * tA, 1.4 * tA, pJ);
    const auto all = compare::window_error(r.t, r.probe[0], ac, 0., std::min(1e-3, 2. * s.geometry.L / s.fluid.c0), pJ);
    std::printf("bed probe  y = %.3f m: plateau RMS %.2f %% (peak %.2f %%), relief RMS %.2f %% (peak %.2f %%), 0-1 ms RMS %.2f %%\n",
                yb, 100. * pl.rms_rel, 100. * pl.peak_rel, 100. * rl.rms_rel, 100. * rl.peak_rel, 100. * all.rms_rel);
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

/// \file foam_settings_main.cpp
/// \brief `foam-settings SCENE.toml [--out FILE] [--end T] [--dt DT] [--set table.key=value]...`
///        writes the OpenFOAM case's caseSettings dictionary from a scene.
///        Exit codes: impact/scene/exit_codes.hpp.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "case_settings.hpp"
#include "impact/scene/exit_codes.hpp"
#include "impact/scene/scene.hpp"

namespace {

/// A command-line error: the message, where to find the usage, exit 2.
int usage_error(const std::string& message) {
  std::fprintf(stderr, "foam-settings: %s\nRun 'foam-settings --help' for usage.\n", message.c_str());
  return impact::kExitUsage;
}

double positive(const std::string& opt, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !(x > 0.)) {
    throw std::invalid_argument(opt + " " + v + ": expected a positive number");
  }
  return x;
}

std::string stem(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string s = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = s.rfind(".toml");
  return dot == std::string::npos ? s : s.substr(0, dot);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace impact;
  CLI::App app{"Writes the caseSettings dictionary of the OpenFOAM impact case from a scene.", "foam-settings"};
  app.footer(
      "Writes the caseSettings dictionary of the OpenFOAM impact case (to stdout\n"
      "without --out). --end and --dt override the run length and the fixed time\n"
      "step without changing the scene; --set overrides a scene key.");
  std::string scene_path, out, end, dt;
  std::vector<std::string> overrides;
  app.add_option("SCENE", scene_path, "The scene file (TOML)")->required()->type_name("SCENE.toml");
  app.add_option("--out", out, "Write the dictionary to FILE instead of stdout")
      ->type_name("FILE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  CLI::Option* end_opt = app.add_option("--end", end, "End time [s], instead of the scene's [run] end_time")
                             ->type_name("T")
                             ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  CLI::Option* dt_opt = app.add_option("--dt", dt, "Fixed time step [s], instead of the scene's [foam] dt")
                            ->type_name("DT")
                            ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--set", overrides, "Override one scene key (value in TOML syntax); repeatable")
      ->type_name("table.key=value")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.allow_extras();  // left-over arguments are reported below, by name

  // Stage 1: options.
  foam::SettingsOptions opt;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ArgumentMismatch& e) {  // "--out: 1 required DIR missing"
    const std::string m = e.what();
    return usage_error(m.ends_with(" missing") ? m.substr(0, m.find(':')) + " needs a value" : m);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {  // --help
      (void)app.exit(e);
      return kExitOk;
    }
    return usage_error(e.what());
  }
  if (const auto rest = app.remaining(); !rest.empty()) {
    const std::string& a = rest.front();
    return usage_error(a + (a.size() > 1 && a[0] == '-' ? ": unknown option" : ": only one scene file"));
  }
  try {
    if (end_opt->count() > 0) opt.end_time = positive("--end", end);
    if (dt_opt->count() > 0) opt.dt = positive("--dt", dt);
  } catch (const std::invalid_argument& e) {
    return usage_error(e.what());
  }
  for (const std::string& o : overrides) {
    try {
      (void)scene::apply_overrides("", "--set", {o});  // the form and the TOML value only
    } catch (const scene::SceneError& e) {
      return usage_error(e.what());
    }
  }
  // Stage 2: scene, settings, output.
  try {
    const scene::Scene s = scene::load(scene_path, overrides, stem(scene_path));
    const std::string dict = foam::case_settings(s, opt);
    if (out.empty()) {
      std::fputs(dict.c_str(), stdout);
    } else {
      std::ofstream f(out, std::ios::binary);
      f << dict;
      if (!f) throw std::runtime_error(out + ": cannot write");
    }
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "foam-settings: %s\n", e.what());
    return kExitBadScene;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "foam-settings: %s\n", e.what());
    return kExitFailed;
  }
  return kExitOk;
}

/// \file foam_settings_main.cpp
/// \brief `foam-settings SCENE.toml [--out FILE] [--end T] [--dt DT] [--set table.key=value]...`
///        writes the OpenFOAM case's caseSettings dictionary from a scene.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case_settings.hpp"
#include "impact/scene/scene.hpp"

namespace {

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: foam-settings SCENE.toml [--out FILE] [--end T] [--dt DT]\n"
               "                     [--set table.key=value]...\n"
               "Writes the caseSettings dictionary of the OpenFOAM impact case (to stdout\n"
               "without --out). --end and --dt override the run length and the fixed time\n"
               "step without changing the scene; --set overrides a scene key.\n");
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
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage(stderr);
    return 2;
  }
  if (args[0] == "-h" || args[0] == "--help") {
    usage(stdout);
    return 0;
  }
  // Stage 1: options.
  std::string scene_path, out;
  foam::SettingsOptions opt;
  std::vector<std::string> overrides;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> const std::string& {
        if (i + 1 >= args.size()) throw std::invalid_argument(a + ": missing value");
        return args[++i];
      };
      if (a == "--out") out = value();
      else if (a == "--end") opt.end_time = positive(a, value());
      else if (a == "--dt") opt.dt = positive(a, value());
      else if (a == "--set") overrides.push_back(value());
      else if (!a.empty() && a[0] == '-') throw std::invalid_argument(a + ": unknown option");
      else if (scene_path.empty()) scene_path = a;
      else throw std::invalid_argument(a + ": only one scene file");
    }
    if (scene_path.empty()) throw std::invalid_argument("no scene file given");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "foam-settings: %s\n", e.what());
    usage(stderr);
    return 2;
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
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "foam-settings: %s\n", e.what());
    return 1;
  }
  return 0;
}

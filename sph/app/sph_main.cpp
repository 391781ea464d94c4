/// \file sph_main.cpp
/// \brief `sph run SCENE [--out DIR] [--end T] [--set table.key=value]...`
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <exception>
#include <string>
#include <vector>

#include "impact/scene/scene.hpp"
#include "impact/sph/run.hpp"
#include "impact/sph/version.hpp"

namespace {

void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: sph run SCENE.toml [--out DIR] [--end T] [--name NAME] [--quiet]\n"
               "                          [--set table.key=value]...\n"
               "       sph --version\n"
               "Runs the scene with the weakly compressible SPH solver and writes\n"
               "DIR/NAME.h5 (NAME defaults to the scene file's stem) and DIR/NAME.xmf.\n"
               "--set overrides one scene key, e.g. --set sph.d0=0.01 --set sph.boundary='\"paper\"'.\n");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace impact;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage(stderr);
    return 2;
  }
  if (args[0] == "--version") {
    std::printf("sph %s\n", sph::kVersion);
    return 0;
  }
  if (args[0] == "-h" || args[0] == "--help") {
    usage(stdout);
    return 0;
  }
  if (args[0] != "run" || args.size() < 2) {
    usage(stderr);
    return 2;
  }
  // Stage 1: options.
  std::string scene_path = args[1];
  std::string name;
  sph::RunOptions opt;
  std::vector<std::string> overrides;
  for (std::size_t k = 2; k < args.size(); ++k) {
    auto need = [&](const char* what) -> std::string {
      if (k + 1 >= args.size()) {
        std::fprintf(stderr, "sph: %s needs a value\n", what);
        std::exit(2);
      }
      return args[++k];
    };
    if (args[k] == "--out") opt.out_dir = need("--out");
    else if (args[k] == "--end") {
      const std::string v = need("--end");
      char* e = nullptr;
      const double t = std::strtod(v.c_str(), &e);
      if (e == v.c_str() || *e || !(t > 0.)) {
        std::fprintf(stderr, "sph: --end %s: expected a positive time in seconds\n", v.c_str());
        return 2;
      }
      opt.end_time = t;
    } else if (args[k] == "--set") overrides.push_back(need("--set"));
    else if (args[k] == "--name") name = need("--name");
    else if (args[k] == "--quiet") opt.progress = false;
    else {
      std::fprintf(stderr, "sph: unknown option '%s'\n", args[k].c_str());
      usage(stderr);
      return 2;
    }
  }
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
    std::printf("particles  %zu fluid, %zu boundary\n", r.n_fluid, r.n_boundary);
    std::printf("steps      %ld to ST %.6g s\n", r.steps, r.end_time);
    std::printf("CT         %.2f s (%.1f ns per particle-step, %.3g pair interactions/s)\n", r.ct_s,
                1e9 * r.ct_s / (static_cast<double>(r.steps) * static_cast<double>(r.n_fluid + r.n_boundary)),
                static_cast<double>(r.pairs) / r.ct_s);
    std::printf("field peak %.4g Pa = %.4f p_J at ST %.4g s, (x, y) = (%.4f, %.4f) m\n", r.peak.p,
                r.peak.p / s.p_J(), r.peak_time, r.peak.x, r.peak.y);
    return 0;
  } catch (const scene::SceneError& e) {
    std::fprintf(stderr, "sph: scene error: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sph: error: %s\n", e.what());
    return 1;
  }
}

/// \file results.cpp
/// \brief A results folder read back through the tables' columns.
#include "impact/compare/results.hpp"

#include "impact/compare/columns.hpp"

namespace impact::compare {

namespace fs = std::filesystem;

scene::Scene results_scene(const fs::path& dir) {
  const fs::path f = dir / "scene.toml";
  if (!fs::is_regular_file(f)) throw ReadError(f.string() + ": missing (compare report writes it beside the tables)");
  try {
    return scene::load(f, {}, dir.filename().string());
  } catch (const scene::SceneError& e) {
    throw ReadError(f.string() + ": not the scene of a results folder: " + e.what());
  }
}

Results read_results(const fs::path& dir) {
  Results r;
  r.dir = dir;
  r.name = dir.filename().string();
  r.scene = results_scene(dir);
  auto rows = [&](auto& table, const auto& columns) {
    if (fs::exists(dir / columns.file)) table = columns::read(columns, dir / columns.file);
  };
  rows(r.very_short, columns::very_short);
  rows(r.wall_agreement, columns::wall_agreement);
  rows(r.wall_impulse, columns::wall_impulse);
  rows(r.short_term, columns::short_term);
  rows(r.long_term, columns::long_term);
  rows(r.dam_break, columns::dam_break);
  rows(r.runs, columns::runs);
  if (fs::exists(dir / columns::runup.file)) columns::read(columns::runup, dir / columns::runup.file, r.runup.emplace());
  if (fs::exists(dir / "series_foam.csv")) {
    Record& s = r.foam_series.emplace();
    s.solver = "foam";
    s.source = (dir / "series_foam.csv").string();
    columns::read(columns::run_series, dir / "series_foam.csv", s);
  }
  return r;
}

}  // namespace impact::compare

/// \file results.hpp
/// \brief A results folder read back: the scene it was made from and its
///        tables, as the rows `compare report` wrote (columns.hpp). `check`
///        and `summary` work on these in memory.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "impact/compare/record.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/scene.hpp"

namespace impact::compare {

/// \brief One results folder. Each table is there when its file is; a
///        table that is used and absent is an error naming the file (need).
struct Results {
  std::filesystem::path dir;
  std::string name;    ///< the folder's name (the scene's)
  scene::Scene scene;  ///< scene.toml: its regime says which tables the folder has
  std::optional<std::vector<VeryShortRow>> very_short;
  std::optional<std::vector<AgreementRow>> wall_agreement;
  std::optional<std::vector<ImpulseRow>> wall_impulse;
  std::optional<std::vector<ShortTermRow>> short_term;
  std::optional<ShortTermSeries> runup;  ///< runup.csv: t and both solvers' run-up
  std::optional<std::vector<LongTermRow>> long_term;
  std::optional<std::vector<DamBreakRow>> dam_break;
  std::optional<std::vector<RunRow>> runs;
  std::optional<Record> foam_series;  ///< series_foam.csv: OpenFOAM's time series (no probes)

  /// The table, or ReadError "<dir>/<file>: cannot open" when the folder has none.
  template <class T>
  [[nodiscard]] const T& need(const std::optional<T>& table, const char* file) const {
    if (!table) throw ReadError((dir / file).string() + ": cannot open (no such file)");
    return *table;
  }
};

/// The scene a results folder was made from: its `scene.toml`, the scene's
/// text as it ran (overrides applied), which `compare report` writes beside
/// the tables. Throws ReadError naming the folder when the file is missing
/// or not a valid scene.
[[nodiscard]] scene::Scene results_scene(const std::filesystem::path& dir);

/// Read a results folder: its scene and every table file it holds (each
/// through its columns); throws ReadError naming the file that is malformed.
[[nodiscard]] Results read_results(const std::filesystem::path& dir);

}  // namespace impact::compare

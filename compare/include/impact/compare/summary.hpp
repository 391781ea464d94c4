/// \file summary.hpp
/// \brief The report over several scenes: REPORT.md with the very-short
///        table of every scene, the agreement figures, the runs' CT and one
///        paragraph per time scale, read back from each scene's tables.
#pragma once

#include <filesystem>
#include <vector>

#include "impact/compare/results.hpp"

namespace impact::compare {

/// \brief Read the tables `compare report` wrote in each scene folder and
///        write out/REPORT.md, out/very_short.csv and out/wall_agreement.csv
///        (all scenes' rows, with a scene column first). With a targets
///        file (the tolerance format of `check`), REPORT.md also lists how
///        many comparisons meet it and each one that misses. Throws
///        ReadError naming a missing or malformed table.
void write_summary(const std::vector<std::filesystem::path>& scene_dirs, const std::filesystem::path& out,
                   const std::filesystem::path& targets = {});
/// The same on folders already read.
void write_summary_results(const std::vector<Results>& folders, const std::filesystem::path& out,
                           const std::filesystem::path& targets = {});

}  // namespace impact::compare

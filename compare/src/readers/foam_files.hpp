/// \file foam_files.hpp
/// \brief How the OpenFOAM reader reads a case's files: the function
///        objects' text tables (joined across restarts and checked to cover
///        the run), OpenFOAM dictionaries, ASCII fields and the snapshots.
#pragma once

#include "impact/compare/record.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace impact::compare::foam_files {

namespace fs = std::filesystem;

/// The words of one line: split at whitespace, parentheses removed.
std::vector<std::string> words(std::string_view line);
/// The whole word as a number, or nothing.
std::optional<double> number(std::string_view s);

/// A text file of a function object: '#' comment lines, then rows of numbers.
struct Table {
  std::string file;
  std::vector<std::vector<std::string>> comments;  ///< '#' lines before the first row, '#' dropped
  std::vector<std::vector<double>> rows;           ///< a name among the numbers (a field) reads NaN
  std::vector<std::size_t> line;                   ///< line number of each row

  [[nodiscard]] std::string where(std::size_t r) const {
    return file + ":" + std::to_string(line[r]);
  }
};


Table read_table(const fs::path& f);
/// Every row has n values.
void check_width(const Table& t, std::size_t n);

/// Columns named by the header (the last comment line), as word offsets;
/// location columns are vectors of three words. Checks the rows' widths.
struct Columns {
  std::map<std::string, std::size_t, std::less<>> at;  ///< first column of each name
  std::size_t width = 0;
};
Columns columns(const Table& t);
std::size_t column(const Table& t, const Columns& c, std::string_view name);

/// The rows of a function object across restarts: pick(table) gives the word
/// offsets wanted from one file (time first) and checks its header. Rows of a
/// file that the next one writes again are dropped. tol: time resolution.
using Pick = std::function<std::vector<std::size_t>(const Table&)>;
std::vector<std::vector<double>> series(const fs::path& pp, const std::string& fo, const std::string& name,
                                        const Pick& pick, double tol);
/// Whether postProcessing/FO/ holds file NAME in any start-time folder (as
/// series would read it).
bool has_file(const fs::path& pp, const std::string& fo, const std::string& name);
/// The series runs from the start to endTime without a missing sample:
/// sample k lies within half an interval `every` of k every (the one a time
/// rounds to), so the first is sample 0 or 1 and each next one the one
/// after; the last lies no more than `end_slack` before endTime.
void check_covers(const std::vector<std::vector<double>>& rows, const std::string& what, double every,
                  double end_slack, double end);
/// The row whose time is nearest ts, within half a time step.
const std::vector<double>& nearest(const std::vector<std::vector<double>>& rows, double ts, double dt,
                                   const std::string& what);

/// Scalar entries 'key value;' of an OpenFOAM dictionary (first one of each key).
using Entries = std::map<std::string, std::string, std::less<>>;  ///< foam::DictEntries
Entries entries(const fs::path& f);
/// The entry as a number; ReadError naming the file and the key without one.
double get(const Entries& e, std::string_view key, const fs::path& f);
/// The numbers of a one-line list entry 'key (a b c);'.
std::vector<double> list_entry(const fs::path& f, std::string_view key);
/// The internal field of an ASCII volScalarField file ("uniform v" gives n copies).
std::vector<double> internal_field(const fs::path& f, std::size_t n);
/// One snapshot: the mid-plane raw files of one time folder.
Snapshot read_snapshot(const fs::path& dir, double t, double pAmb);

/// The y of each probe location of a probes file's header ("# Probe k (x y z)").
std::vector<double> probe_heights(const Table& t);
/// The (x, y) of each probe location of a probes file's header.
std::vector<std::pair<double, double>> probe_points(const Table& t);
/// The cell of a column (edges ascending) that holds y, or the number of cells.
std::size_t cell_of(const std::vector<double>& edges, double y);
/// The columns of a probes file: t and every probe.
std::vector<std::size_t> all_columns(std::size_t n_probes);

}  // namespace impact::compare::foam_files

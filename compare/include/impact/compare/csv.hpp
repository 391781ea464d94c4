/// \file csv.hpp
/// \brief A CSV file as text fields: the header's column names and the rows.
///        The suite's own tables are read through their columns
///        (columns.hpp); the experiments' data files through this directly.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace impact::compare {

/// A parsed CSV table: the header's column names and the rows' fields.
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  /// Index of a column; throws ReadError naming the file when absent.
  [[nodiscard]] std::size_t col(const std::string& name) const;
  /// The number in a row's column (NaN for an empty field); throws ReadError
  /// naming the file for a field that is not a number.
  [[nodiscard]] double number(const std::vector<std::string>& row, const std::string& name) const;
  /// The same for the row's k-th field.
  [[nodiscard]] double number_at(const std::vector<std::string>& row, std::size_t k) const;
  std::string source;
};

/// Read a CSV file written by the suite (quoted fields may hold commas);
/// throws ReadError naming the file and line.
[[nodiscard]] Csv read_csv(const std::filesystem::path& file);

}  // namespace impact::compare

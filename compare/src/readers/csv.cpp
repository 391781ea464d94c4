/// \file csv.cpp
/// \brief CSV files as text fields, and the suite's tables read through
///        their columns.
#include "impact/compare/csv.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "impact/compare/columns.hpp"
#include "impact/compare/record.hpp"

namespace impact::compare {

namespace fs = std::filesystem;

std::size_t Csv::col(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw ReadError(source + ": no column '" + name + "'");
}

double Csv::number(const std::vector<std::string>& row, const std::string& name) const {
  return number_at(row, col(name));
}

double Csv::number_at(const std::vector<std::string>& row, std::size_t k) const {
  const std::string& s = row[k];
  if (s.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0')
    throw ReadError(source + ": '" + s + "' in column " + columns[k] + " is not a number");
  return v;
}

Csv read_csv(const fs::path& file) {
  std::ifstream f(file);
  if (!f) throw ReadError(file.string() + ": cannot open");
  Csv c;
  c.source = file.string();
  auto split = [&](const std::string& line, int n) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"') quoted = !quoted;
      else if (ch == ',' && !quoted) out.emplace_back();
      else out.back() += ch;
    }
    if (quoted) throw ReadError(file.string() + ":" + std::to_string(n) + ": unterminated quote");
    return out;
  };
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty()) continue;
    auto fields = split(line, n);
    if (c.columns.empty()) {
      c.columns = std::move(fields);
      continue;
    }
    if (fields.size() != c.columns.size())
      throw ReadError(file.string() + ":" + std::to_string(n) + ": " + std::to_string(fields.size()) +
                      " fields, the header has " + std::to_string(c.columns.size()));
    c.rows.push_back(std::move(fields));
  }
  if (c.columns.empty()) throw ReadError(file.string() + ": empty table");
  return c;
}

namespace columns::detail {

void bad_field(const Csv& c, std::size_t row, std::size_t k, const char* what) {
  throw ReadError(c.source + ": row " + std::to_string(row + 1) + ": '" + c.rows[row][k] + "' in column " +
                  c.columns[k] + " " + what);
}

void expect_header(const Csv& c, const std::vector<std::string>& expected) {
  if (c.columns == expected) return;
  auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
  };
  throw ReadError(c.source + ": header '" + joined(c.columns) + "', expected '" + joined(expected) + "'");
}

}  // namespace columns::detail

}  // namespace impact::compare

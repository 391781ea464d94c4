/// \file columns.hpp
/// \brief The columns of every CSV table the suite writes and reads back,
///        named once: each table is a list of (column, member of its row
///        type) that `compare report` writes and `check`, `summary` and the
///        tests read into the same rows. A file whose header is not its
///        table's columns is refused. A column with a Markdown heading is
///        also a column of the table's Markdown form (tables.md).
#pragma once

#include <array>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "impact/compare/csv.hpp"
#include "impact/compare/solvers.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/format.hpp"

namespace impact::compare::columns {

/// One column of a table of rows: its name, the member it holds, whether
/// the field is written in quotes (free text that may hold commas), and
/// where the column is in the Markdown table too, its heading and cell.
template <class Row, class T>
struct Field {
  const char* name;
  T Row::*member;
  bool quoted = false;
  const char* heading = nullptr;            ///< none: a CSV column only
  std::string (*cell)(const T&) = nullptr;  ///< the Markdown cell of a value
  /// The same column, shown in the Markdown table under `h`.
  constexpr Field md(const char* h, std::string (*c)(const T&)) const {
    Field f = *this;
    f.heading = h;
    f.cell = c;
    return f;
  }
};
template <class Row, class T>
constexpr Field<Row, T> field(const char* name, T Row::*member) {
  return {name, member, false};
}
template <class Row>
constexpr Field<Row, std::string> text(const char* name, std::string Row::*member) {
  return {name, member, true};
}

/// A table of rows: the file's name and its fields in column order.
template <class Row, class... F>
struct Rows {
  using row_type = Row;
  const char* file;
  std::tuple<F...> fields;
};
template <class Row, class... T>
constexpr Rows<Row, Field<Row, T>...> rows(const char* file, Field<Row, T>... f) {
  return {file, {f...}};
}

/// One column of a time-series table: its name, the series it holds, and
/// whether it is always there (else written when the series is as long as
/// the first column).
template <class S>
struct Column {
  const char* name;
  std::vector<double> S::*member;
  bool always = true;
};
template <class S, std::size_t N>
struct Series {
  const char* file;  ///< empty where the name depends on the run (series_<solver>.csv)
  std::array<Column<S>, N> columns;
};

/// The Markdown cells of the tables' columns.
namespace cell {
inline std::string solver(const std::string& id) { return long_name(id); }
inline std::string solver_short(const std::string& id) { return short_name(id); }
inline std::string words(const std::string& s) { return s; }
inline std::string number(const double& v) { return csv_field(v); }
/// Four significant digits; "-" for no value.
inline std::string g4(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? fmt::format("{:.4g}", *v) : std::string("-");
}
inline std::string g4d(const double& v) { return g4(v); }
/// A relative change in % with one decimal, signed or not.
inline std::string change(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? fmt::format("{:.1f} %", 100. * *v) : std::string("-");
}
inline std::string signed_change(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? fmt::format("{:+.1f} %", 100. * *v) : std::string("-");
}
}  // namespace cell

// --- the suite's tables --------------------------------------------------

inline constexpr auto very_short = rows(
    "very_short.csv", field("solver", &VeryShortRow::solver), field("c0", &VeryShortRow::c0),
    field("st", &VeryShortRow::st), field("peak_pa", &VeryShortRow::peak_pa), field("pj_pa", &VeryShortRow::pj_pa),
    field("rel_err", &VeryShortRow::rel_err), field("ct_s", &VeryShortRow::ct_s));

inline constexpr auto wall_agreement =
    rows("wall_agreement.csv", field("c0", &AgreementRow::c0), field("pair", &AgreementRow::pair),
         field("window", &AgreementRow::window), field("rms_rel", &AgreementRow::rms_rel),
         field("peak_rel", &AgreementRow::peak_rel));

inline constexpr auto wall_impulse =
    rows("wall_impulse.csv", field("y", &ImpulseRow::y), field("window_s", &ImpulseRow::window_s),
         field("cooker_peregrine_pas", &ImpulseRow::cooker_peregrine), field("acoustic_pas", &ImpulseRow::acoustic),
         field("sph_pas", &ImpulseRow::sph), field("foam_pas", &ImpulseRow::foam));

inline constexpr auto short_term = rows(
    "short_term.csv", field("solver", &ShortTermRow::solver).md("solver", cell::solver),
    field("c0", &ShortTermRow::c0), field("st", &ShortTermRow::st).md("ST [s]", cell::number),
    field("peak_pa", &ShortTermRow::peak_pa).md("gauge [Pa]", cell::g4),
    field("peak_abs_pa", &ShortTermRow::peak_abs_pa).md("absolute [Pa]", cell::g4),
    field("y_m", &ShortTermRow::y_m).md("y [m]", cell::g4),
    field("mean_pa", &ShortTermRow::mean_pa).md("mean 6-10 ms [Pa]", cell::g4),
    field("repro_rel", &ShortTermRow::repro_rel).md("v0 x 1.01 change", cell::change),
    field("ct_s", &ShortTermRow::ct_s).md("CT [s]", cell::g4),
    text("status", &ShortTermRow::status).md("status", cell::words));

inline constexpr auto long_term = rows(
    "long_term.csv", field("solver", &LongTermRow::solver), field("fr", &LongTermRow::fr),
    field("regime", &LongTermRow::regime), field("runup_m", &LongTermRow::runup_m),
    field("runup_t_s", &LongTermRow::runup_t_s), field("h1_m", &LongTermRow::h1_m),
    field("h1_theory_m", &LongTermRow::h1_theory_m), field("bore_speed_mps", &LongTermRow::bore_speed_mps),
    field("bore_speed_theory_mps", &LongTermRow::bore_speed_theory_mps),
    field("wall_force_npm", &LongTermRow::wall_force_npm), field("ref_force_npm", &LongTermRow::ref_force_npm),
    field("ct_s", &LongTermRow::ct_s), text("status", &LongTermRow::status));

inline constexpr auto dam_break =
    rows("dam_break.csv", field("solver", &DamBreakRow::solver).md("solver", cell::solver_short),
         field("metric", &DamBreakRow::metric).md("metric", cell::words),
         field("z_or_x", &DamBreakRow::z_or_x).md("Z, tau or y [m]", cell::g4d),
         field("measured", &DamBreakRow::measured).md("measured", cell::g4),
         field("experiment", &DamBreakRow::experiment).md("experiment", cell::g4),
         field("rel_err", &DamBreakRow::rel_err).md("rel. error", cell::signed_change),
         text("status", &DamBreakRow::status).md("status", cell::words));

inline constexpr auto runs =
    rows("runs.csv", field("solver", &RunRow::solver), field("scene", &RunRow::scene),
         text("settings", &RunRow::settings), field("ct_s", &RunRow::ct_s), field("steps", &RunRow::steps),
         text("source", &RunRow::source));

inline constexpr Series<ShortTermSeries, 5> runup{
    "runup.csv",
    {{{"t", &ShortTermSeries::t},
      {"sph_m", &ShortTermSeries::sph_runup},
      {"foam_m", &ShortTermSeries::foam_runup},
      {"sph_thick_m", &ShortTermSeries::sph_runup_thick},
      {"foam_thick_m", &ShortTermSeries::foam_runup_thick}}}};

inline constexpr Series<ShortTermSeries, 3> cavitation{
    "cavitation.csv",
    {{{"t", &ShortTermSeries::t}, {"sph_m2", &ShortTermSeries::sph_area}, {"foam_m2", &ShortTermSeries::foam_area}}}};

inline constexpr Series<EnergyBudget, 7> energy{"energy.csv",
                                                {{{"t", &EnergyBudget::t},
                                                  {"kinetic", &EnergyBudget::kinetic},
                                                  {"potential", &EnergyBudget::potential},
                                                  {"elastic", &EnergyBudget::elastic},
                                                  {"inflow", &EnergyBudget::inflow},
                                                  {"removed", &EnergyBudget::removed},
                                                  {"dissipated", &EnergyBudget::dissipated}}}};

/// series_<solver>.csv: a run's time series besides the wall probes.
inline constexpr Series<Record, 12> run_series{"",
                                               {{{"t", &Record::t},
                                                 {"p_max", &Record::p_max},
                                                 {"p_max_x", &Record::p_max_x},
                                                 {"p_max_y", &Record::p_max_y},
                                                 {"wall_force", &Record::wall_force},
                                                 {"e_kinetic", &Record::e_kinetic, false},
                                                 {"e_potential", &Record::e_potential, false},
                                                 {"e_elastic", &Record::e_elastic, false},
                                                 {"water_volume", &Record::water_volume, false},
                                                 {"water_mass", &Record::water_mass, false},
                                                 {"pair_min", &Record::pair_min, false},
                                                 {"ct", &Record::ct, false}}}};

// --- writing and reading -------------------------------------------------

namespace detail {
inline void put(std::string& o, const std::string& v, bool quoted) { o += quoted ? "\"" + v + "\"" : v; }
inline void put(std::string& o, double v, bool) { o += csv_field(v); }
inline void put(std::string& o, const std::optional<double>& v, bool) { o += v ? csv_field(*v) : std::string(); }
inline void put(std::string& o, long v, bool) { o += std::to_string(v); }

[[noreturn]] void bad_field(const Csv& c, std::size_t row, std::size_t k, const char* what);
inline void get(const Csv& c, std::size_t i, std::size_t k, std::string& v) { v = c.rows[i][k]; }
inline void get(const Csv& c, std::size_t i, std::size_t k, double& v) { v = c.number_at(c.rows[i], k); }
inline void get(const Csv& c, std::size_t i, std::size_t k, std::optional<double>& v) {
  const double x = c.number_at(c.rows[i], k);
  v = std::isfinite(x) ? std::optional<double>(x) : std::nullopt;
}
inline void get(const Csv& c, std::size_t i, std::size_t k, long& v) {
  const std::string& s = c.rows[i][k];
  char* end = nullptr;
  v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0') bad_field(c, i, k, "is not a whole number");
}
/// Throws ReadError naming the file when its header is not `expected`.
void expect_header(const Csv& c, const std::vector<std::string>& expected);
}  // namespace detail

/// The header line of a table, without its newline.
template <class Table>
std::string header(const Table& t) {
  std::string o;
  std::apply([&](const auto&... f) { ((o += (o.empty() ? "" : ","), o += f.name), ...); }, t.fields);
  return o;
}

/// One row as a CSV line, without its newline.
template <class Table>
std::string line(const Table& t, const typename Table::row_type& r) {
  std::string o;
  bool first = true;
  std::apply(
      [&](const auto&... f) {
        ((o += first ? "" : ",", first = false, detail::put(o, r.*(f.member), f.quoted)), ...);
      },
      t.fields);
  return o;
}

/// The whole table as CSV text.
template <class Table>
std::string csv(const Table& t, const std::vector<typename Table::row_type>& rows) {
  std::string o = header(t) + "\n";
  for (const auto& r : rows) o += line(t, r) + "\n";
  return o;
}

/// The table's Markdown form: its columns that have a heading, each row's
/// cells through the column's own formatting.
template <class Table>
std::string markdown(const Table& t, const std::vector<typename Table::row_type>& rows) {
  std::string head = "|", rule = "|";
  auto heading = [&](const auto& f) {
    if (!f.heading) return;
    head.append(" ").append(f.heading).append(" |");
    rule.append("---|");
  };
  std::apply([&](const auto&... f) { (heading(f), ...); }, t.fields);
  std::string o = head + "\n" + rule + "\n";
  for (const auto& r : rows) {
    o += "|";
    auto put = [&](const auto& f) {
      if (f.heading) o.append(" ").append(f.cell(r.*(f.member))).append(" |");
    };
    std::apply([&](const auto&... f) { (put(f), ...); }, t.fields);
    o += "\n";
  }
  return o;
}

/// The rows of a CSV file read through the table's columns; throws ReadError
/// naming the file for a header other than the table's or a bad field.
template <class Table>
std::vector<typename Table::row_type> read(const Table& t, const std::filesystem::path& file) {
  const Csv c = read_csv(file);
  std::vector<std::string> names;
  std::apply([&](const auto&... f) { (names.emplace_back(f.name), ...); }, t.fields);
  detail::expect_header(c, names);
  std::vector<typename Table::row_type> out(c.rows.size());
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    std::size_t k = 0;
    std::apply([&](const auto&... f) { (detail::get(c, i, k++, out[i].*(f.member)), ...); }, t.fields);
  }
  return out;
}

/// A time-series table as CSV text: the columns that are always there and
/// the optional ones as long as the first.
template <class S, std::size_t N>
std::string csv(const Series<S, N>& t, const S& s) {
  const std::size_t n = (s.*(t.columns[0].member)).size();
  std::vector<const std::vector<double>*> cols;
  std::string o;
  for (const auto& c : t.columns)
    if (c.always || (s.*(c.member)).size() == n) {
      if (!cols.empty()) o += ',';
      o += c.name;
      cols.push_back(&(s.*(c.member)));
    }
  o += "\n";
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (k) o += ',';
      o += csv_field((*cols[k])[i]);
    }
    o += "\n";
  }
  return o;
}

/// A time-series table read back into `s`: every column the table always
/// has, and of the optional ones those the file has, in the table's order;
/// throws ReadError naming the file otherwise.
template <class S, std::size_t N>
void read(const Series<S, N>& t, const std::filesystem::path& file, S& s) {
  const Csv c = read_csv(file);
  std::vector<std::string> expected;
  std::vector<std::vector<double> S::*> members;
  std::size_t k = 0;
  for (const auto& col : t.columns) {
    const bool here = k < c.columns.size() && c.columns[k] == col.name;
    if (!here && !col.always) continue;
    expected.emplace_back(col.name);
    members.push_back(col.member);
    k += here;
  }
  detail::expect_header(c, expected);
  for (std::size_t j = 0; j < members.size(); ++j) {
    auto& v = s.*(members[j]);
    v.clear();
    for (const auto& row : c.rows) v.push_back(c.number_at(row, j));
  }
}

}  // namespace impact::compare::columns

/// \file csv.cpp
/// \brief The tables' CSV files of a results folder, each written whole
///        (a .part file renamed).
#include "impact/compare/columns.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/format.hpp"
#include "markdown.hpp"
#include "text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "impact/compare/paper.hpp"
#include "impact/compare/reference.hpp"

namespace impact::compare {

using namespace text;

void write_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".part";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
    f << text;
    f.close();
    if (!f) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

namespace {

/// wall_pressure_<solver>.csv: one column per probe height.
std::string wall_pressure_csv(const Record& r) {
  std::ostringstream o;
  o << "t";
  for (double y : r.heights) o << ",y=" << num(y);
  o << "\n";
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    o << num(r.t[i]);
    for (const auto& p : r.probe) o << "," << num(p[i]);
    o << "\n";
  }
  return o.str();
}

/// gauges.csv: the water depth at the gauges, each run on its own times.
std::string gauges_csv(const Inputs& in) {
  std::ostringstream ga;
  ga << "solver,t";
  for (double x : in.scene.probes.gauges) ga << ",x=" << num(x);
  ga << "\n";
  for (const Record* r : in.runs()) {
    if (r->gauge_depth.size() != in.scene.probes.gauges.size()) continue;
    for (std::size_t i = 0; i < r->t.size(); ++i) {
      ga << r->solver << "," << num(r->t[i]);
      for (const auto& d : r->gauge_depth) ga << "," << num(d[i]);
      ga << "\n";
    }
  }
  return ga.str();
}

template <class Table, class Data>
void write(const std::filesystem::path& dir, const Table& table, const Data& data) {
  write_file(dir / table.file, columns::csv(table, data));
}

}  // namespace

std::vector<RunRow> run_rows(const Inputs& in) {
  std::vector<RunRow> out;
  for (const Record* r : in.runs()) out.push_back({r->solver, in.scene.name, r->settings, r->ct_s, r->steps, r->source});
  return out;
}

void write_tables(const Inputs& in, const Tables& T, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  write_file(dir / "scene.toml", in.scene.text);  // the scene as it ran: check and summary read its regime
  if (in.scene.regime() == scene::Regime::acoustic) {
    write(dir, columns::very_short, T.very_short);
    write(dir, columns::wall_agreement, T.wall_agreement);
    write(dir, columns::wall_impulse, T.impulse);
    write(dir, columns::short_term, T.short_term);
    write(dir, columns::runup, T.short_series);
    write(dir, columns::cavitation, T.short_series);
  } else {
    write(dir, columns::long_term, T.long_term);
    write(dir, columns::runup, T.short_series);
    if (T.energy) write(dir, columns::energy, *T.energy);
    write_file(dir / "gauges.csv", gauges_csv(in));
    if (in.scene.experiment.name != scene::ExperimentName::none) write(dir, columns::dam_break, T.dam_break);
  }
  write(dir, columns::runs, run_rows(in));
  for (const Record* r : in.runs()) {
    write_file(dir / ("wall_pressure_" + r->solver + ".csv"), wall_pressure_csv(*r));
    write_file(dir / ("series_" + r->solver + ".csv"), columns::csv(columns::run_series, *r));
  }
  if (in.scene.regime() == scene::Regime::acoustic) {
    write_file(dir / "wall_pressure_acoustic.csv", wall_pressure_csv(in.acoustic));
    write_file(dir / "tables.md", markdown(in, T));
  } else {
    write_file(dir / "tables.md", long_term_markdown(in, T));
  }
}

}  // namespace impact::compare

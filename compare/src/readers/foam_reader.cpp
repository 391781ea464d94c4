/// \file foam_reader.cpp
/// \brief read_foam: an OpenFOAM case's COMPLETE marker, its caseSettings and
///        controlDict, and one reader per function object of
///        system/sampling, joined into one Record on the wall probes' times.
#include "impact/compare/foam_reader.hpp"

#include "foam_files.hpp"
#include "impact/foam/case_schema.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace impact::compare {

namespace {

namespace fs = std::filesystem;
namespace schema = foam::schema;
using namespace foam_files;
using Rows = std::vector<std::vector<double>>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// What every function object's reader needs of the case: its folders, its
/// caseSettings and controlDict, and the sampling they imply.
/// compressibleInterFoam runs at a fixed step dt, its probes every
/// probeEvery steps and its other series every step; interFoam adapts its
/// step (at most sampleInterval) and samples everything at the step nearest
/// each whole sampleInterval, so that is its rows' spacing dt (within half
/// a step), and its last sample is at endTime.
struct Case {
  fs::path dir, pp, cs_file;
  Entries cs;
  std::string app;  ///< controlDict's application (empty when it names none)
  bool inco = false;
  bool debian_solver = false;  ///< Debian's compressibleInterFoam ran, not the suite's
  double pAmb = 0., dt = 0., end = 0., zThick = 0., cell = 0.;
  double interval = 0.;  ///< the probes' sampling interval
  double end_gap = 0.;   ///< how far before endTime a series may end
  double tol = 0.;       ///< time resolution
  std::vector<double> edges;  ///< interFoam: the y of a column's cell edges (graded rows above the water)

  /// A function object's rows, checked to cover the run at `every` (the
  /// compressible case's fixed steps land on every sample; interFoam samples
  /// at the step nearest each interval, its steps at most one interval long,
  /// so within half an interval of it).
  Rows rows(const schema::FunctionObject& fo, const Pick& pick, double every) const {
    Rows r = series(pp, fo.name, fo.file, pick, tol);
    check_covers(r, (pp / fo.name).string(), every, end_gap + 0.5 * dt, end);
    return r;
  }
  [[nodiscard]] std::string where(const schema::FunctionObject& fo) const { return (pp / fo.name).string(); }
};

/// The case's dictionaries: caseSettings and controlDict.
Case read_case(const fs::path& dir) {
  Case c;
  c.dir = dir;
  c.cs_file = dir / "system" / "caseSettings";
  c.cs = entries(c.cs_file);
  const auto solver = c.cs.find(schema::key::solver);
  c.inco = solver != c.cs.end() && solver->second == schema::incompressible_solver;
  c.pAmb = get(c.cs, schema::key::pAmb, c.cs_file);
  c.dt = get(c.cs, c.inco ? schema::key::sampleInterval : schema::key::deltaT, c.cs_file);
  c.end = get(c.cs, schema::key::endTime, c.cs_file);
  c.zThick = get(c.cs, schema::key::zThick, c.cs_file);
  c.cell = get(c.cs, schema::key::cell, c.cs_file);
  c.interval = c.inco ? c.dt : get(c.cs, schema::key::probeEvery, c.cs_file) * c.dt;
  c.end_gap = c.inco ? 0. : c.interval;
  c.tol = 1e-3 * c.dt;
  c.pp = dir / "postProcessing";
  if (!fs::is_directory(c.pp)) throw ReadError(c.pp.string() + ": missing folder");
  // The application that ran (controlDict, set by Allrun): the suite's own
  // impactCompressibleInterFoam, or Debian's compressibleInterFoam where the
  // suite's was not built.
  const auto cd = entries(dir / "system" / "controlDict");
  if (const auto app = cd.find("application"); app != cd.end()) c.app = app->second;
  c.debian_solver = !c.inco && (c.app.empty() || c.app == schema::compressible_solver);
  if (c.inco) {
    c.edges = list_entry(c.cs_file, schema::key::yEdges);
    if (c.edges.size() < 2 || !std::is_sorted(c.edges.begin(), c.edges.end()) ||
        std::adjacent_find(c.edges.begin(), c.edges.end()) != c.edges.end())
      throw ReadError(c.cs_file.string() + ": " + schema::key::yEdges + " does not rise from cell to cell");
  }
  return c;
}

/// COMPLETE: "CT <s> s" and "ranks <n>". Sets the CT; returns the ranks when given.
std::optional<double> read_complete(const fs::path& dir, Record& r) {
  const fs::path complete = dir / schema::complete;
  if (!fs::exists(complete)) throw ReadError(complete.string() + ": missing, the run is not complete");
  std::optional<double> ct, ranks;
  std::ifstream in(complete);
  for (std::string s; std::getline(in, s);) {
    const auto w = words(s);
    if (w.size() >= 2 && w[0] == schema::complete_ct) ct = number(w[1]);
    if (w.size() >= 2 && w[0] == schema::complete_ranks) ranks = number(w[1]);
  }
  if (!ct) throw ReadError(complete.string() + ": no CT line");
  r.ct_s = *ct;
  return ranks;
}

/// wallProbes: "# Probe k (x y z)" lines for k = 0, 1, ... (then "# Probe 0 1 ..."
/// and "# Time"), then t and one value per probe. Sets the probe heights.
Rows read_wall_probes(const Case& c, Record& r) {
  return c.rows(
      schema::wall_probes,
      [&](const Table& t) {
        const std::vector<double> ys = probe_heights(t);
        if (!r.heights.empty() && ys != r.heights)
          throw ReadError(t.file + ": other probe locations than the first file's");
        r.heights = ys;
        return all_columns(ys.size());
      },
      c.interval);
}

/// What a reader of the results should know: Debian's solver with the
/// cavitation floor creates water; its restarted run departs from the
/// straight one (it keeps state, dgdt and the phase densities after the
/// pressure equation, that the time folders do not hold).
void warnings(const Case& c, Record& r) {
  if (const auto cav = c.cs.find(schema::key::cavitation);
      c.debian_solver && cav != c.cs.end() && cav->second != "none")
    r.warnings.push_back(c.dir.string() +
                         ": Debian's compressibleInterFoam ran (the suite's impactCompressibleInterFoam was "
                         "not built): it clips the pressure at pMin and creates water there, so its water mass "
                         "is not conserved");
  std::vector<double> starts;
  for (const auto& d : fs::directory_iterator(c.pp / schema::wall_probes.name))
    if (const auto t = number(d.path().filename().string()); d.is_directory() && t) starts.push_back(*t);
  std::sort(starts.begin(), starts.end());
  if (starts.size() > 1 && c.debian_solver) {
    std::string at;
    for (std::size_t k = 1; k < starts.size(); ++k) {
      at += fmt::format("{}{:g}", k > 1 ? ", " : "", starts[k]);
    }
    r.warnings.push_back(c.dir.string() + ": a restarted run (restarts at t = " + at +
                         " s): a compressibleInterFoam restart does not reproduce the straight run "
                         "(1.1e-3 p_J at the first step after it, 2.5e-2 p_J 1e-4 s later on the coarse "
                         "case); run from t = 0 for reference results");
  }
}

/// A per-step (interFoam: per-sample) series of one column named by the header.
Rows one_column(const Case& c, const schema::FunctionObject& fo, const char* name) {
  return c.rows(
      fo, [name](const Table& t) { return std::vector<std::size_t>{0, column(t, columns(t), name)}; }, c.dt);
}

/// wallForce: t and the gauge-pressure force on the wall per slab thickness.
/// The integral of p over the wall face less pAmb times its area; a case
/// written before that holds the forces function object's pressure force.
Rows read_wall_force(const Case& c) {
  if (has_file(c.pp, schema::wall_force_forces.name, schema::wall_force_forces.file))
    return one_column(c, schema::wall_force_forces, "pressure_x");
  Rows r = c.rows(
      schema::wall_force,
      [](const Table& t) {
        const Columns cols = columns(t);
        return std::vector<std::size_t>{0, column(t, cols, "areaIntegratep"), column(t, cols, "Area")};
      },
      c.dt);
  for (auto& row : r) row = {row[0], row[1] - c.pAmb * row[2]};
  return r;
}

/// pressureMinMax: t, the field's largest p and where (a parallel fieldMinMax has processor columns).
Rows read_min_max(const Case& c) {
  return c.rows(
      schema::pressure_min_max,
      [](const Table& t) {
        const Columns cols = columns(t);
        const std::size_t loc = column(t, cols, "locationmax");
        return std::vector<std::size_t>{0, column(t, cols, "max"), loc, loc + 1};
      },
      c.dt);
}

/// wallColumn and wallNextColumn: alpha.water in every cell of the wall's
/// column and of the next one out (cases written before it lack it), with
/// the top of each cell.
struct WallColumns {
  Rows column, next;
  std::vector<double> y, top;
};

WallColumns read_wall_columns(const Case& c) {
  WallColumns w;
  if (!c.inco && !c.cs.contains(schema::key::fieldEvery)) return w;  // written without them
  w.column = c.rows(
      schema::wall_column,
      [&](const Table& t) {
        w.y = probe_heights(t);
        return all_columns(w.y.size());
      },
      c.interval);
  for (double y : w.y) {
    if (!c.inco) {
      w.top.push_back(y + 0.5 * c.cell);
      continue;
    }
    const std::size_t j = cell_of(c.edges, y);
    if (j + 1 >= c.edges.size()) throw ReadError(c.where(schema::wall_column) + ": a probe outside the mesh's column");
    w.top.push_back(c.edges[j + 1]);
  }
  if (fs::is_directory(c.pp / schema::wall_next_column.name)) {
    w.next = c.rows(
        schema::wall_next_column,
        [&](const Table& t) {
          if (probe_heights(t) != w.y)
            throw ReadError(t.file + ": other heights than the wall's column (" + std::string(schema::wall_column.name) +
                            ")");
          return all_columns(w.y.size());
        },
        c.interval);
  }
  return w;
}

/// floorFields: the water area at the cavitation floor, (t, area), from p
/// and alpha.water in the time folders (compressibleInterFoam cases written
/// with fieldEvery); the initial state is above the floor.
std::vector<std::pair<double, double>> read_floor_area(const Case& c) {
  std::vector<std::pair<double, double>> area;
  if (c.inco || !c.cs.contains(schema::key::fieldEvery)) return area;
  const double pMin = get(c.cs, schema::key::pMin, c.cs_file);
  const auto n_cells = static_cast<std::size_t>(get(c.cs, schema::key::nCells, c.cs_file));
  const double at_floor = pMin * (1. + 1e-6) + 1e-6;
  for (const auto& d : fs::directory_iterator(c.dir)) {
    const auto t = number(d.path().filename().string());
    if (!d.is_directory() || !t || *t <= 0. || !fs::exists(d.path() / "alpha.water") || !fs::exists(d.path() / "p"))
      continue;
    const auto p = internal_field(d.path() / "p", n_cells);
    const auto a = internal_field(d.path() / "alpha.water", n_cells);
    double sum = 0.;
    for (std::size_t k = 0; k < n_cells; ++k)
      if (p[k] <= at_floor) sum += std::clamp(a[k], 0., 1.) * c.cell * c.cell;
    area.emplace_back(*t, sum);
  }
  area.emplace_back(0., 0.);
  std::sort(area.begin(), area.end());
  if (area.size() < 2) throw ReadError(c.dir.string() + ": no time folder holds p and alpha.water (floorFields)");
  return area;
}

/// waterGauges (interFoam cases with [probes] gauges): alpha.water in every
/// cell of the column at each gauge; the depth is the sum of alpha times the
/// cell's height. cells[k] holds (probe column, cell height) of gauge k.
struct Gauges {
  Rows rows;
  std::vector<std::vector<std::pair<std::size_t, double>>> cells;
};

Gauges read_gauges(const Case& c, Record& r) {
  Gauges g;
  if (c.inco) r.gauge_x = list_entry(c.cs_file, schema::key::gaugeX);
  if (r.gauge_x.empty()) return g;
  const std::vector<double> cell_x = list_entry(c.cs_file, schema::key::gaugeCellX);
  if (cell_x.size() != r.gauge_x.size())
    throw ReadError(c.cs_file.string() + ": " + schema::key::gaugeCellX + " and " + schema::key::gaugeX +
                    " differ in length");
  const std::string what = c.where(schema::water_gauges);
  std::vector<std::pair<double, double>> points;
  g.rows = c.rows(
      schema::water_gauges,
      [&](const Table& t) {
        points = probe_points(t);
        return all_columns(points.size());
      },
      c.interval);
  g.cells.resize(r.gauge_x.size());
  for (std::size_t k = 0; k < r.gauge_x.size(); ++k) {
    std::vector<bool> seen(c.edges.size() - 1, false);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (std::abs(points[i].first - cell_x[k]) > 1e-6 * std::max(1., std::abs(cell_x[k]))) continue;
      const std::size_t j = cell_of(c.edges, points[i].second);
      if (j + 1 >= c.edges.size() || seen[j])
        throw ReadError(what + ": probe " + std::to_string(i) + " is outside the column or its cell's second probe");
      seen[j] = true;
      g.cells[k].emplace_back(1 + i, c.edges[j + 1] - c.edges[j]);
    }
    if (std::find(seen.begin(), seen.end(), false) != seen.end()) {
      const std::string b = fmt::format(": the gauge at x = {:g} m does not probe every cell of its column", r.gauge_x[k]);
      throw ReadError(what + b);
    }
  }
  r.gauge_depth.assign(r.gauge_x.size(), {});
  return g;
}

/// snapshot<k>/<time>/: the mid-plane at each snapshot time, in time order.
void read_snapshots(const Case& c, Record& r) {
  for (const auto& d : fs::directory_iterator(c.pp)) {
    if (!d.is_directory() || !d.path().filename().string().starts_with(schema::snapshot_prefix)) continue;
    for (const auto& td : fs::directory_iterator(d.path())) {
      const auto t = number(td.path().filename().string());
      if (td.is_directory() && t) r.snapshots.push_back(read_snapshot(td.path(), *t, c.pAmb));
    }
  }
  std::sort(r.snapshots.begin(), r.snapshots.end(), [](const Snapshot& a, const Snapshot& b) { return a.t < b.t; });
}

/// The settings in words; ranks from COMPLETE, else the processor folders.
std::string settings(const Case& c, std::optional<double> ranks) {
  if (!ranks) {
    int n = 0;
    for (const auto& d : fs::directory_iterator(c.dir))
      n += d.is_directory() && d.path().filename().string().starts_with("processor");
    ranks = n > 0 ? n : 1.;
  }
  const std::string app = c.app.empty() ? "OpenFOAM" : c.app;
  const int n = static_cast<int>(*ranks);
  if (c.inco) {
    const auto co = c.cs.find(schema::key::maxCo);
    return fmt::format("{}, cells {:g} m near the water, adaptive dt (Courant {}), {} rank{}", app, c.cell,
                       co == c.cs.end() ? "?" : co->second, n, n == 1 ? "" : "s");
  }
  return fmt::format("{}, cells {:g} m, dt {:.3g} s, {} rank{}", app, c.cell, c.dt, n, n == 1 ? "" : "s");
}

/// The computing time at each sample: the solver log's ExecutionTime after
/// each "Time =" line. Left empty when the log is absent or does not cover
/// the series (a restarted run logs only its last part). interFoam's steps
/// are those of its log (its series are per sample).
void read_log(const Case& c, Record& r) {
  if (c.inco) r.steps = 0;
  if (c.app.empty()) return;
  const double match = c.inco ? c.tol : 0.5 * c.dt;  // a log time is a sample's within this
  std::ifstream log(c.dir / ("log." + c.app));
  std::vector<std::pair<double, double>> clock;  // (t, execution time)
  std::optional<double> t_now;
  for (std::string line; log && std::getline(log, line);) {
    const auto w = words(line);
    if (w.size() == 3 && w[0] == "Time" && w[1] == "=") {
      t_now = number(w[2]);
      if (c.inco) ++r.steps;
    } else if (t_now && w.size() >= 3 && w[0] == "ExecutionTime" && w[1] == "=")
      if (const auto e = number(w[2])) clock.emplace_back(*t_now, *e);
  }
  std::size_t j = 0;
  for (double t : r.t) {
    while (j + 1 < clock.size() && clock[j].first < t - match) ++j;
    if (j >= clock.size() || std::abs(clock[j].first - t) > match) {
      r.ct.clear();
      break;
    }
    r.ct.push_back(clock[j].second);
  }
}

/// The cavitated area at t, interpolated between the field writes (NaN outside them).
double area_at(const std::vector<std::pair<double, double>>& a, double t, double dt) {
  for (std::size_t k = 0; k + 1 < a.size(); ++k)
    if (t >= a[k].first - 0.5 * dt && t <= a[k + 1].first + 0.5 * dt) {
      const double w = std::clamp((t - a[k].first) / (a[k + 1].first - a[k].first), 0., 1.);
      return a[k].second + w * (a[k + 1].second - a[k].second);
    }
  return kNaN;
}

}  // namespace

Record read_foam(const fs::path& case_dir) {
  if (!fs::is_directory(case_dir)) throw ReadError(case_dir.string() + ": no such case folder");
  Record r;
  r.solver = "foam";
  r.source = case_dir.string();
  const std::optional<double> ranks = read_complete(case_dir, r);
  const Case c = read_case(case_dir);

  const Rows probes = read_wall_probes(c, r);
  warnings(c, r);
  const Rows minmax = read_min_max(c);
  const Rows force = read_wall_force(c);
  const Rows volume = one_column(c, schema::water_volume, "volIntegratealpha.water");
  // interFoam's water is incompressible: its mass is rho0 times the volume (no series)
  const Rows mass = c.inco ? Rows{} : one_column(c, schema::water_mass, "weightedVolIntegratealpha.water");
  r.steps = static_cast<long>(minmax.size());  // interFoam: from its log, below
  const WallColumns wall = read_wall_columns(c);
  const auto floor_area = read_floor_area(c);
  const Gauges gauges = read_gauges(c, r);

  // Everything on the wall probes' times.
  const double dt = c.dt;
  r.probe.assign(r.heights.size(), {});
  for (const auto& row : probes) {
    const double t = row[0];
    r.t.push_back(t);
    for (std::size_t k = 0; k < r.heights.size(); ++k) r.probe[k].push_back(row[1 + k] - c.pAmb);
    const auto& m = nearest(minmax, t, dt, c.where(schema::pressure_min_max));
    r.p_max.push_back(m[1] - c.pAmb);
    r.p_max_x.push_back(m[2]);
    r.p_max_y.push_back(m[3]);
    r.wall_force.push_back(nearest(force, t, dt, c.where(schema::wall_force))[1] / c.zThick);
    r.water_volume.push_back(nearest(volume, t, dt, c.where(schema::water_volume))[1] / c.zThick);
    if (!c.inco) r.water_mass.push_back(nearest(mass, t, dt, c.where(schema::water_mass))[1] / c.zThick);
    if (!wall.column.empty()) {
      // the top of the highest cell of the wall's column that is water (alpha >= 0.5)
      const auto& alpha = nearest(wall.column, t, dt, c.where(schema::wall_column));
      double top = 0.;
      for (std::size_t k = 0; k < wall.y.size(); ++k)
        if (alpha[1 + k] >= 0.5) top = std::max(top, wall.top[k]);
      r.runup.push_back(top);
      if (!wall.next.empty()) {
        // the same where the next column out is water too: two cells thick
        const auto& next = nearest(wall.next, t, dt, c.where(schema::wall_next_column));
        double thick = 0.;
        for (std::size_t k = 0; k < wall.y.size(); ++k)
          if (alpha[1 + k] >= 0.5 && next[1 + k] >= 0.5) thick = std::max(thick, wall.top[k]);
        r.runup_thick.push_back(thick);
      }
    }
    if (!gauges.rows.empty()) {
      const auto& alpha = nearest(gauges.rows, t, dt, c.where(schema::water_gauges));
      for (std::size_t k = 0; k < gauges.cells.size(); ++k) {
        double depth = 0.;
        for (const auto& [col, dy] : gauges.cells[k]) depth += std::clamp(alpha[col], 0., 1.) * dy;
        r.gauge_depth[k].push_back(depth);
      }
    }
    if (!floor_area.empty()) r.area_at_floor.push_back(area_at(floor_area, t, dt));
  }
  read_snapshots(c, r);
  r.settings = settings(c, ranks);
  read_log(c, r);
  return r;
}

}  // namespace impact::compare

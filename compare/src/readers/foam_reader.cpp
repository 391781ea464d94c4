/// \file foam_reader.cpp
/// \brief read_foam: the function objects' text files of an OpenFOAM case.
#include "impact/compare/foam_reader.hpp"

#include "case_schema.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace impact::compare {

namespace schema = foam::schema;
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The words of one line: split at whitespace, parentheses removed.
std::vector<std::string> words(std::string_view line) {
  std::vector<std::string> w(1);
  for (const char c : line) {
    if (c == '(' || c == ')') continue;
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!w.back().empty()) w.emplace_back();
    } else {
      w.back() += c;
    }
  }
  if (w.back().empty()) w.pop_back();
  return w;
}

/// The whole word as a number, or nothing.
std::optional<double> number(std::string_view s) {
  double v = 0.;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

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

Table read_table(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw ReadError(f.string() + ": missing or unreadable");
  Table t;
  t.file = f.string();
  std::string s;
  for (std::size_t n = 1; std::getline(in, s); ++n) {
    if (in.eof())
      throw ReadError(t.file + ":" + std::to_string(n) + ": line cut short (no end of line)");
    std::vector<std::string> w = words(s);
    if (w.empty()) continue;
    if (w[0][0] == '#') {
      if (!t.rows.empty()) continue;
      w[0].erase(0, 1);
      if (w[0].empty()) w.erase(w.begin());
      t.comments.push_back(std::move(w));
      continue;
    }
    std::vector<double> row;
    row.reserve(w.size());
    for (const std::string& x : w) {
      if (const auto v = number(x))
        row.push_back(*v);
      else if (std::isalpha(static_cast<unsigned char>(x[0])))
        row.push_back(kNaN);
      else
        throw ReadError(t.file + ":" + std::to_string(n) + ": malformed value '" + x + "'");
    }
    t.rows.push_back(std::move(row));
    t.line.push_back(n);
  }
  return t;
}

/// Every row has n values.
void check_width(const Table& t, std::size_t n) {
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r].size() != n) {
      throw ReadError(t.where(r) + ": " + std::to_string(t.rows[r].size()) + " values, expected " +
                      std::to_string(n) + " (line cut short or malformed)");
    }
  }
}

/// Columns named by the header (the last comment line), as word offsets;
/// location columns are vectors of three words. Checks the rows' widths.
struct Columns {
  std::map<std::string, std::size_t, std::less<>> at;  ///< first column of each name
  std::size_t width = 0;
};
Columns columns(const Table& t) {
  if (t.comments.empty()) throw ReadError(t.file + ": no header line");
  Columns c;
  for (const std::string& name : t.comments.back()) {
    c.at.emplace(name, c.width);
    c.width += name.starts_with("location") ? 3 : 1;
  }
  check_width(t, c.width);
  return c;
}
std::size_t column(const Table& t, const Columns& c, std::string_view name) {
  const auto it = c.at.find(name);
  if (it == c.at.end())
    throw ReadError(t.file + ": no column " + std::string(name) + " in the header");
  return it->second;
}

/// One function object's file over all its start-time folders: postProcessing/
/// FO/<start>/NAME, and NAME_<time> (stem_<time>.ext) where OpenFOAM found NAME
/// already there; in time order.
std::vector<std::pair<double, Table>> pieces(const fs::path& pp, const std::string& fo,
                                             const std::string& name) {
  const fs::path dir = pp / fo;
  if (!fs::is_directory(dir)) throw ReadError(dir.string() + ": missing folder");
  const std::string stem = fs::path(name).stem().string(),
                    ext = fs::path(name).extension().string();
  struct Found {
    double start, order;
    fs::path file;
  };
  std::vector<Found> found;
  for (const auto& d : fs::directory_iterator(dir)) {
    const auto start = number(d.path().filename().string());
    if (!d.is_directory() || !start) continue;
    for (const auto& f : fs::directory_iterator(d.path())) {
      const std::string n = f.path().filename().string();
      if (n == name) {
        found.push_back({*start, -1., f.path()});
      } else if (n.size() > stem.size() + 1 + ext.size() && n.starts_with(stem + "_") &&
                 n.ends_with(ext)) {
        const auto t = number(
            std::string_view(n).substr(stem.size() + 1, n.size() - stem.size() - 1 - ext.size()));
        if (t) found.push_back({*start, *t, f.path()});
      }
    }
  }
  if (found.empty()) throw ReadError((dir / "<start time>" / name).string() + ": missing file");
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    return a.start != b.start ? a.start < b.start : a.order < b.order;
  });
  std::vector<std::pair<double, Table>> out;
  for (const Found& f : found) out.emplace_back(f.start, read_table(f.file));
  return out;
}

/// The rows of a function object across restarts: pick(table) gives the word
/// offsets wanted from one file (time first) and checks its header. Rows of a
/// file that the next one writes again are dropped: those after the next
/// file's start time and those from its first row on. tol: time resolution.
using Pick = std::function<std::vector<std::size_t>(const Table&)>;
std::vector<std::vector<double>> series(const fs::path& pp, const std::string& fo,
                                        const std::string& name, const Pick& pick, double tol) {
  const auto ps = pieces(pp, fo, name);
  std::vector<std::vector<double>> out;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const Table& t = ps[k].second;
    const std::vector<std::size_t> cols = pick(t);
    const bool last = k + 1 == ps.size();
    const double next_start = last ? 0. : ps[k + 1].first;
    const bool next_rows = !last && !ps[k + 1].second.rows.empty();
    const double next_first = next_rows ? ps[k + 1].second.rows.front()[0] : 0.;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      std::vector<double> v;
      v.reserve(cols.size());
      for (const std::size_t c : cols) {
        if (!std::isfinite(t.rows[r][c]))
          throw ReadError(t.where(r) + ": a number is expected in column " + std::to_string(c + 1));
        v.push_back(t.rows[r][c]);
      }
      if (r > 0 && !(v[0] > t.rows[r - 1][cols[0]]))
        throw ReadError(t.where(r) + ": time does not increase");
      if (!last && (v[0] > next_start + tol || (next_rows && v[0] > next_first - tol))) break;
      out.push_back(std::move(v));
    }
  }
  return out;
}

/// The series runs from the start to endTime without a missing sample: it
/// ends at most one probe interval before endTime, and no two samples (nor
/// the start, t = 0, and the first) lie two sampling steps apart.
void check_covers(const std::vector<std::vector<double>>& rows, const std::string& what,
                  double every, double dt, double interval, double end) {
  if (rows.empty()) throw ReadError(what + ": no rows");
  double prev = 0.;
  for (const auto& r : rows) {
    if (r[0] - prev > 2. * every - 0.5 * dt) {
      char b[96];
      std::snprintf(b, sizeof b, ": samples missing between t = %.6g s and %.6g s", prev, r[0]);
      throw ReadError(what + b);
    }
    prev = r[0];
  }
  if (end - prev > interval + 0.5 * dt) {
    char b[128];
    std::snprintf(b, sizeof b, ": truncated, ends at t = %.6g s, the run's endTime is %.6g s", prev,
                  end);
    throw ReadError(what + b);
  }
}

/// The row whose time is nearest ts, within half a time step.
const std::vector<double>& nearest(const std::vector<std::vector<double>>& rows, double ts,
                                   double dt, const std::string& what) {
  auto it = std::lower_bound(rows.begin(), rows.end(), ts,
                             [](const std::vector<double>& r, double t) { return r[0] < t; });
  if (it == rows.end() || (it != rows.begin() && ts - (*(it - 1))[0] < (*it)[0] - ts)) --it;
  if (it == rows.end() || !(std::abs((*it)[0] - ts) <= 0.5 * dt)) {
    char b[96];
    std::snprintf(b, sizeof b, ": no row within half a time step of t = %.10g s", ts);
    throw ReadError(what + b);
  }
  return *it;
}

/// Scalar entries 'key value;' of an OpenFOAM dictionary (first one of each key).
std::map<std::string, std::string, std::less<>> entries(const fs::path& f) {
  std::ifstream in(f);
  if (!in) throw ReadError(f.string() + ": missing or unreadable");
  std::map<std::string, std::string, std::less<>> e;
  for (std::string s; std::getline(in, s);) {
    const std::vector<std::string> w = words(s.substr(0, s.find("//")));
    if (w.size() == 2 && w[1].size() > 1 && w[1].back() == ';')
      e.emplace(w[0], w[1].substr(0, w[1].size() - 1));
  }
  return e;
}
double get(const std::map<std::string, std::string, std::less<>>& e, std::string_view key,
           const fs::path& f) {
  const auto it = e.find(key);
  const auto v = it == e.end() ? std::nullopt : number(it->second);
  if (!v) throw ReadError(f.string() + ": no number for " + std::string(key));
  return *v;
}

/// The numbers of a one-line list entry 'key (a b c);' of an OpenFOAM
/// dictionary (the first line whose first word is key).
std::vector<double> list_entry(const fs::path& f, std::string_view key) {
  std::ifstream in(f);
  if (!in) throw ReadError(f.string() + ": missing or unreadable");
  for (std::string s; std::getline(in, s);) {
    std::vector<std::string> w = words(s.substr(0, s.find("//")));
    if (w.empty() || w[0] != key) continue;
    std::vector<double> v;
    for (std::size_t i = 1; i < w.size(); ++i) {
      std::string x = w[i];
      if (!x.empty() && x.back() == ';') x.pop_back();
      if (x.empty()) continue;
      const auto n = number(x);
      if (!n) throw ReadError(f.string() + ": " + std::string(key) + ": '" + x + "' is not a number");
      v.push_back(*n);
    }
    return v;
  }
  throw ReadError(f.string() + ": no list " + std::string(key));
}

/// The internal field of an ASCII volScalarField file ("uniform v" gives n copies).
std::vector<double> internal_field(const fs::path& f, std::size_t n) {
  std::ifstream in(f);
  if (!in) throw ReadError(f.string() + ": missing or unreadable");
  std::string w;
  while (in >> w && w != "internalField") {
  }
  if (!in) throw ReadError(f.string() + ": no internalField");
  in >> w;
  if (w == "uniform") {
    double v = 0.;
    if (!(in >> v)) throw ReadError(f.string() + ": internalField uniform without a value");
    return std::vector<double>(n, v);
  }
  std::size_t count = 0;
  char open = 0;
  if (w != "nonuniform" || !(in >> w) || w != "List<scalar>" || !(in >> count >> open) || open != '(')
    throw ReadError(f.string() + ": internalField is neither uniform nor a nonuniform List<scalar>");
  if (count != n)
    throw ReadError(f.string() + ": " + std::to_string(count) + " values, the mesh has " + std::to_string(n) + " cells");
  std::vector<double> v(count);
  for (double& x : v)
    if (!(in >> x)) throw ReadError(f.string() + ": internalField cut short");
  return v;
}

/// One snapshot: the mid-plane raw files of one time folder.
Snapshot read_snapshot(const fs::path& dir, double t, double pAmb) {
  const Table P = read_table(dir / "p_midPlane.raw");
  const Table A = read_table(dir / "alpha.water_midPlane.raw");
  const Table U = read_table(dir / "U_midPlane.raw");
  const Columns cp = columns(P), ca = columns(A), cu = columns(U);
  const std::size_t x = column(P, cp, "x"), y = column(P, cp, "y"), p = column(P, cp, "p");
  const std::size_t a = column(A, ca, "alpha.water"), ax = column(A, ca, "x"),
                    ay = column(A, ca, "y");
  const std::size_t ux = column(U, cu, "U_x"), uy = column(U, cu, "U_y");
  const std::size_t uxx = column(U, cu, "x"), uxy = column(U, cu, "y");
  if (A.rows.size() != P.rows.size() || U.rows.size() != P.rows.size()) {
    throw ReadError(dir.string() + ": p, alpha.water and U have different numbers of cells");
  }
  Snapshot s;
  s.t = t;
  for (std::size_t i = 0; i < P.rows.size(); ++i) {
    const auto& rp = P.rows[i];
    if (A.rows[i][ax] != rp[x] || A.rows[i][ay] != rp[y] || U.rows[i][uxx] != rp[x] ||
        U.rows[i][uxy] != rp[y]) {
      throw ReadError(A.where(i) + " or " + U.where(i) + ": not the cell of " + P.where(i));
    }
    s.x.push_back(rp[x]);
    s.y.push_back(rp[y]);
    s.p.push_back(rp[p] - pAmb);
    s.u.push_back(U.rows[i][ux]);
    s.v.push_back(U.rows[i][uy]);
    s.alpha.push_back(A.rows[i][a]);
    s.type.push_back(A.rows[i][a] >= 0.5 ? 0u : 3u);
  }
  return s;
}

/// A probe coordinate of a header to 10 significant digits: the case writes
/// at 17 (so that a restart starts from the exact state), which shows the
/// mesh's rounding of the location (0.012500000000000002 for 0.0125).
double header_coordinate(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return std::strtod(b, nullptr);
}

/// The y of each probe location of a probes file's header: "# Probe k (x y z)"
/// for k = 0, 1, ...; checks that every row holds t and one value per probe.
std::vector<double> probe_heights(const Table& t) {
  std::vector<double> ys;
  for (const auto& c : t.comments)
    if (c.size() == 5 && c[0] == "Probe" && c[1] == std::to_string(ys.size()) && number(c[3]))
      ys.push_back(header_coordinate(*number(c[3])));
  if (ys.empty()) throw ReadError(t.file + ": no probe locations in the header");
  check_width(t, 1 + ys.size());
  return ys;
}

/// The (x, y) of each probe location of a probes file's header, as
/// probe_heights.
std::vector<std::pair<double, double>> probe_points(const Table& t) {
  std::vector<std::pair<double, double>> xy;
  for (const auto& c : t.comments)
    if (c.size() == 5 && c[0] == "Probe" && c[1] == std::to_string(xy.size()) && number(c[2]) && number(c[3]))
      xy.emplace_back(header_coordinate(*number(c[2])), header_coordinate(*number(c[3])));
  if (xy.empty()) throw ReadError(t.file + ": no probe locations in the header");
  check_width(t, 1 + xy.size());
  return xy;
}

/// The cell of a column (edges ascending) that holds y: its index, or the
/// number of cells when none does.
std::size_t cell_of(const std::vector<double>& edges, double y) {
  const auto it = std::upper_bound(edges.begin(), edges.end(), y);
  if (it == edges.begin() || it == edges.end()) return edges.size() - 1;
  return static_cast<std::size_t>(it - edges.begin()) - 1;
}

/// The columns of a probes file: t and every probe.
std::vector<std::size_t> all_columns(std::size_t n_probes) {
  std::vector<std::size_t> cols(1 + n_probes);
  for (std::size_t k = 0; k < cols.size(); ++k) cols[k] = k;
  return cols;
}

}  // namespace

Record read_foam(const fs::path& case_dir) {
  if (!fs::is_directory(case_dir)) throw ReadError(case_dir.string() + ": no such case folder");
  Record r;
  r.solver = "foam";
  r.source = case_dir.string();

  // The run finished: COMPLETE holds "CT <s> s" and "ranks <n>".
  const fs::path complete = case_dir / schema::complete;
  if (!fs::exists(complete))
    throw ReadError(complete.string() + ": missing, the run is not complete");
  std::optional<double> ct, ranks;
  std::ifstream in(complete);
  for (std::string s; std::getline(in, s);) {
    const auto w = words(s);
    if (w.size() >= 2 && w[0] == schema::complete_ct) ct = number(w[1]);
    if (w.size() >= 2 && w[0] == schema::complete_ranks) ranks = number(w[1]);
  }
  if (!ct) throw ReadError(complete.string() + ": no CT line");
  r.ct_s = *ct;

  // The case's numbers. compressibleInterFoam runs at a fixed step dt, its
  // probes every probeEvery steps and its other series every step; interFoam
  // (solver interFoam) adapts its step and samples everything at whole
  // sampleInterval, so that is its rows' spacing dt, and its last sample is
  // at endTime.
  const fs::path cs_file = case_dir / "system" / "caseSettings";
  const auto cs = entries(cs_file);
  const auto solver = cs.find(schema::key::solver);
  const bool inco = solver != cs.end() && solver->second == schema::incompressible_solver;
  const double pAmb = get(cs, schema::key::pAmb, cs_file);
  const double dt = get(cs, inco ? schema::key::sampleInterval : schema::key::deltaT, cs_file);
  const double end = get(cs, schema::key::endTime, cs_file), zThick = get(cs, schema::key::zThick, cs_file);
  const double interval = inco ? dt : get(cs, schema::key::probeEvery, cs_file) * dt;
  const double end_gap = inco ? 0. : interval;  // how far before endTime a series may end
  const double tol = 1e-3 * dt;
  const fs::path pp = case_dir / "postProcessing";
  if (!fs::is_directory(pp)) throw ReadError(pp.string() + ": missing folder");

  // Wall probes: "# Probe k (x y z)" lines for k = 0, 1, ... (then "# Probe 0 1 ..."
  // and "# Time"), then t and one value per probe.
  const auto probes = series(
      pp, schema::wall_probes.name, schema::wall_probes.file,
      [&](const Table& t) {
        const std::vector<double> ys = probe_heights(t);
        if (!r.heights.empty() && ys != r.heights)
          throw ReadError(t.file + ": other probe locations than the first file's");
        r.heights = ys;
        return all_columns(ys.size());
      },
      tol);
  check_covers(probes, (pp / schema::wall_probes.name).string(), interval, dt, end_gap, end);
  // The application that ran (controlDict, set by Allrun): the suite's own
  // impactCompressibleInterFoam, or Debian's compressibleInterFoam where the
  // suite's was not built.
  const auto cd = entries(case_dir / "system" / "controlDict");
  const auto app = cd.find("application");
  const bool debian_solver = !inco && (app == cd.end() || app->second == schema::compressible_solver);
  if (const auto cav = cs.find(schema::key::cavitation);
      debian_solver && cav != cs.end() && cav->second != "none")
    r.warnings.push_back(case_dir.string() +
                         ": Debian's compressibleInterFoam ran (the suite's impactCompressibleInterFoam was "
                         "not built): it clips the pressure at pMin and creates water there, so its water mass "
                         "is not conserved");
  // A restart: the series are joined, but Debian's compressibleInterFoam
  // keeps state that the time folders do not hold (the alpha source dgdt and
  // the phase densities after the pressure equation), so its restarted run
  // departs from the straight one; the suite's solver writes that state.
  std::vector<double> starts;
  for (const auto& d : fs::directory_iterator(pp / schema::wall_probes.name))
    if (const auto t = number(d.path().filename().string()); d.is_directory() && t) starts.push_back(*t);
  std::sort(starts.begin(), starts.end());
  if (starts.size() > 1 && debian_solver) {
    std::string at;
    for (std::size_t k = 1; k < starts.size(); ++k) {
      char b[32];
      std::snprintf(b, sizeof b, "%s%g", k > 1 ? ", " : "", starts[k]);
      at += b;
    }
    r.warnings.push_back(case_dir.string() + ": a restarted run (restarts at t = " + at +
                         " s): a compressibleInterFoam restart does not reproduce the straight run "
                         "(1.1e-3 p_J at the first step after it, 2.5e-2 p_J 1e-4 s later on the coarse "
                         "case); run from t = 0 for reference results");
  }

  // Per-step (interFoam: per-sample) series, by header names (a parallel
  // fieldMinMax has processor columns), each checked to cover the run.
  auto per_step = [&](const foam::schema::FunctionObject& fo, auto pick) {
    auto rows = series(pp, fo.name, fo.file, pick, tol);
    check_covers(rows, (pp / fo.name).string(), dt, dt, end_gap, end);
    return rows;
  };
  auto one_column = [](const char* name) {
    return [name](const Table& t) { return std::vector<std::size_t>{0, column(t, columns(t), name)}; };
  };
  const auto minmax = per_step(schema::pressure_min_max, [](const Table& t) {
    const Columns c = columns(t);
    const std::size_t loc = column(t, c, "locationmax");
    return std::vector<std::size_t>{0, column(t, c, "max"), loc, loc + 1};
  });
  const auto force = per_step(schema::wall_force, one_column("pressure_x"));
  const auto volume = per_step(schema::water_volume, one_column("volIntegratealpha.water"));
  // interFoam's water is incompressible: its mass is rho0 times the volume (no series)
  const auto mass = inco ? std::vector<std::vector<double>>{}
                         : per_step(schema::water_mass, one_column("weightedVolIntegratealpha.water"));
  r.steps = static_cast<long>(minmax.size());  // interFoam: from its log, below

  // The y of the cell edges of a column: interFoam cases list them (graded
  // rows above the water), a compressibleInterFoam case has square cells.
  const double cell = get(cs, schema::key::cell, cs_file);
  std::vector<double> edges;
  if (inco) {
    edges = list_entry(cs_file, schema::key::yEdges);
    if (edges.size() < 2 || !std::is_sorted(edges.begin(), edges.end()) ||
        std::adjacent_find(edges.begin(), edges.end()) != edges.end())
      throw ReadError(cs_file.string() + ": " + schema::key::yEdges + " does not rise from cell to cell");
  }

  // Run-up (cases written with the wall column: interFoam ones, and
  // compressibleInterFoam ones whose caseSettings holds fieldEvery) and the
  // water at the cavitation floor (compressibleInterFoam).
  std::vector<std::vector<double>> column, next_column;
  std::vector<double> column_y, column_top;
  std::vector<std::pair<double, double>> floor_area;  // (t, area)
  if (inco || cs.contains(schema::key::fieldEvery)) {
    column = series(
        pp, schema::wall_column.name, schema::wall_column.file,
        [&](const Table& t) {
          column_y = probe_heights(t);
          return all_columns(column_y.size());
        },
        tol);
    check_covers(column, (pp / schema::wall_column.name).string(), interval, dt, end_gap, end);
    for (double y : column_y) {
      if (!inco) {
        column_top.push_back(y + 0.5 * cell);
        continue;
      }
      const std::size_t j = cell_of(edges, y);
      if (j + 1 >= edges.size())
        throw ReadError((pp / schema::wall_column.name).string() + ": a probe outside the mesh's column");
      column_top.push_back(edges[j + 1]);
    }
    // the next column out (cases written before it lack it)
    if (fs::is_directory(pp / schema::wall_next_column.name)) {
      next_column = series(
          pp, schema::wall_next_column.name, schema::wall_next_column.file,
          [&](const Table& t) {
            if (probe_heights(t) != column_y)
              throw ReadError(t.file + ": other heights than the wall's column (" +
                              std::string(schema::wall_column.name) + ")");
            return all_columns(column_y.size());
          },
          tol);
      check_covers(next_column, (pp / schema::wall_next_column.name).string(), interval, dt, end_gap, end);
    }
  }
  if (!inco && cs.contains(schema::key::fieldEvery)) {
    const double pMin = get(cs, schema::key::pMin, cs_file);
    const auto n_cells = static_cast<std::size_t>(get(cs, "nCells", cs_file));
    const double at_floor = pMin * (1. + 1e-6) + 1e-6;
    for (const auto& d : fs::directory_iterator(case_dir)) {
      const auto t = number(d.path().filename().string());
      if (!d.is_directory() || !t || *t <= 0. || !fs::exists(d.path() / "alpha.water") || !fs::exists(d.path() / "p"))
        continue;
      const auto p = internal_field(d.path() / "p", n_cells);
      const auto a = internal_field(d.path() / "alpha.water", n_cells);
      double area = 0.;
      for (std::size_t c = 0; c < n_cells; ++c)
        if (p[c] <= at_floor) area += std::clamp(a[c], 0., 1.) * cell * cell;
      floor_area.emplace_back(*t, area);
    }
    floor_area.emplace_back(0., 0.);  // the initial state is above the floor
    std::sort(floor_area.begin(), floor_area.end());
    if (floor_area.size() < 2) throw ReadError(case_dir.string() + ": no time folder holds p and alpha.water (floorFields)");
  }

  // Water-depth gauges (interFoam cases with [probes] gauges): alpha.water in
  // every cell of the column at each gauge; the depth is the sum of alpha
  // times the cell's height. gauge_cells[k] holds (probe column, cell height)
  // of gauge k.
  std::vector<std::vector<double>> gauges;
  std::vector<std::vector<std::pair<std::size_t, double>>> gauge_cells;
  if (inco) r.gauge_x = list_entry(cs_file, schema::key::gaugeX);
  if (!r.gauge_x.empty()) {
    const std::vector<double> cell_x = list_entry(cs_file, "gaugeCellX");
    if (cell_x.size() != r.gauge_x.size())
      throw ReadError(cs_file.string() + ": gaugeCellX and gaugeX differ in length");
    const std::string what = (pp / schema::water_gauges.name).string();
    std::vector<std::pair<double, double>> points;
    gauges = series(
        pp, schema::water_gauges.name, schema::water_gauges.file,
        [&](const Table& t) {
          points = probe_points(t);
          return all_columns(points.size());
        },
        tol);
    check_covers(gauges, what, interval, dt, end_gap, end);
    gauge_cells.resize(r.gauge_x.size());
    for (std::size_t k = 0; k < r.gauge_x.size(); ++k) {
      std::vector<bool> seen(edges.size() - 1, false);
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (std::abs(points[i].first - cell_x[k]) > 1e-6 * std::max(1., std::abs(cell_x[k]))) continue;
        const std::size_t j = cell_of(edges, points[i].second);
        if (j + 1 >= edges.size() || seen[j])
          throw ReadError(what + ": probe " + std::to_string(i) + " is outside the column or its cell's second probe");
        seen[j] = true;
        gauge_cells[k].emplace_back(1 + i, edges[j + 1] - edges[j]);
      }
      if (std::find(seen.begin(), seen.end(), false) != seen.end()) {
        char b[96];
        std::snprintf(b, sizeof b, ": the gauge at x = %g m does not probe every cell of its column", r.gauge_x[k]);
        throw ReadError(what + b);
      }
    }
    r.gauge_depth.assign(r.gauge_x.size(), {});
  }

  r.probe.assign(r.heights.size(), {});
  for (const auto& row : probes) {
    const double t = row[0];
    r.t.push_back(t);
    for (std::size_t k = 0; k < r.heights.size(); ++k) r.probe[k].push_back(row[1 + k] - pAmb);
    const auto& m = nearest(minmax, t, dt, (pp / schema::pressure_min_max.name).string());
    r.p_max.push_back(m[1] - pAmb);
    r.p_max_x.push_back(m[2]);
    r.p_max_y.push_back(m[3]);
    r.wall_force.push_back(nearest(force, t, dt, (pp / schema::wall_force.name).string())[1] / zThick);
    r.water_volume.push_back(nearest(volume, t, dt, (pp / schema::water_volume.name).string())[1] / zThick);
    if (!inco)
      r.water_mass.push_back(nearest(mass, t, dt, (pp / schema::water_mass.name).string())[1] / zThick);
    if (!column.empty()) {
      // the top of the highest cell of the wall's column that is water (alpha >= 0.5)
      const auto& alpha = nearest(column, t, dt, (pp / schema::wall_column.name).string());
      double top = 0.;
      for (std::size_t k = 0; k < column_y.size(); ++k)
        if (alpha[1 + k] >= 0.5) top = std::max(top, column_top[k]);
      r.runup.push_back(top);
      if (!next_column.empty()) {
        // the same where the next column out is water too: two cells thick
        const auto& next = nearest(next_column, t, dt, (pp / schema::wall_next_column.name).string());
        double thick = 0.;
        for (std::size_t k = 0; k < column_y.size(); ++k)
          if (alpha[1 + k] >= 0.5 && next[1 + k] >= 0.5) thick = std::max(thick, column_top[k]);
        r.runup_thick.push_back(thick);
      }
    }
    if (!gauges.empty()) {
      const auto& alpha = nearest(gauges, t, dt, (pp / schema::water_gauges.name).string());
      for (std::size_t k = 0; k < gauge_cells.size(); ++k) {
        double depth = 0.;
        for (const auto& [col, dy] : gauge_cells[k]) depth += std::clamp(alpha[col], 0., 1.) * dy;
        r.gauge_depth[k].push_back(depth);
      }
    }
    if (!floor_area.empty()) {
      // the area at the floor between the field writes (NaN outside them)
      double area = kNaN;
      for (std::size_t k = 0; k + 1 < floor_area.size(); ++k)
        if (t >= floor_area[k].first - 0.5 * dt && t <= floor_area[k + 1].first + 0.5 * dt) {
          const double w = std::clamp((t - floor_area[k].first) / (floor_area[k + 1].first - floor_area[k].first), 0., 1.);
          area = floor_area[k].second + w * (floor_area[k + 1].second - floor_area[k].second);
          break;
        }
      r.area_at_floor.push_back(area);
    }
  }

  // Snapshots: postProcessing/snapshot<k>/<time>/.
  for (const auto& d : fs::directory_iterator(pp)) {
    if (!d.is_directory() || !d.path().filename().string().starts_with(schema::snapshot_prefix)) continue;
    for (const auto& td : fs::directory_iterator(d.path())) {
      const auto t = number(td.path().filename().string());
      if (td.is_directory() && t) r.snapshots.push_back(read_snapshot(td.path(), *t, pAmb));
    }
  }
  std::sort(r.snapshots.begin(), r.snapshots.end(),
            [](const Snapshot& a, const Snapshot& b) { return a.t < b.t; });

  // Settings in words; ranks from COMPLETE, else the processor folders.
  if (!ranks) {
    ranks = 1.;
    int n = 0;
    for (const auto& d : fs::directory_iterator(case_dir)) {
      n += d.is_directory() && d.path().filename().string().starts_with("processor");
    }
    if (n > 0) ranks = n;
  }
  char b[160];
  if (inco) {
    const auto co = cs.find("maxCo");
    std::snprintf(b, sizeof b, "%s, cells %g m near the water, adaptive dt (Courant %s), %d rank%s",
                  app == cd.end() ? "OpenFOAM" : app->second.c_str(), cell,
                  co == cs.end() ? "?" : co->second.c_str(), static_cast<int>(*ranks), *ranks == 1. ? "" : "s");
  } else {
    std::snprintf(b, sizeof b, "%s, cells %g m, dt %.3g s, %d rank%s",
                  app == cd.end() ? "OpenFOAM" : app->second.c_str(), cell, dt,
                  static_cast<int>(*ranks), *ranks == 1. ? "" : "s");
  }
  r.settings = b;

  // Computing time at each sample: the solver log's ExecutionTime after each
  // "Time =" line. Left empty when the log is absent or does not cover the
  // series (a restarted run logs only its last part). interFoam's steps are
  // those of its log (its series are per sample).
  if (inco) r.steps = 0;
  const double match = inco ? tol : 0.5 * dt;  // a log time is a sample's within this
  if (app != cd.end()) {
    std::ifstream log(case_dir / ("log." + app->second));
    std::vector<std::pair<double, double>> clock;  // (t, execution time)
    std::optional<double> t_now;
    for (std::string line; log && std::getline(log, line);) {
      const auto w = words(line);
      if (w.size() == 3 && w[0] == "Time" && w[1] == "=") {
        t_now = number(w[2]);
        if (inco) ++r.steps;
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
  return r;
}

}  // namespace impact::compare

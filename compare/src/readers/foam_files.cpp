/// \file foam_files.cpp
#include "foam_files.hpp"

#include "impact/foam/case_dict.hpp"

#include <fmt/format.h>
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

namespace impact::compare::foam_files {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

/// The words of one line: split at whitespace, parentheses removed.
std::vector<std::string> words(std::string_view line) { return foam::dict_words(line); }

/// The whole word as a number, or nothing.
std::optional<double> number(std::string_view s) {
  double v = 0.;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

/// A text file of a function object: '#' comment lines, then rows of numbers.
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

namespace {

/// A function object's file in one start-time folder of postProcessing/FO/:
/// NAME, or NAME_<time> (stem_<time>.ext) where OpenFOAM found NAME already
/// there.
struct Piece {
  double start, order;
  fs::path file;
};

/// Every piece of file NAME in the start-time folders of dir (none: empty).
std::vector<Piece> find_pieces(const fs::path& dir, const std::string& name) {
  const std::string stem = fs::path(name).stem().string(),
                    ext = fs::path(name).extension().string();
  std::vector<Piece> found;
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
  return found;
}

}  // namespace

/// One function object's file over all its start-time folders, in time order.
std::vector<std::pair<double, Table>> pieces(const fs::path& pp, const std::string& fo,
                                             const std::string& name) {
  const fs::path dir = pp / fo;
  if (!fs::is_directory(dir)) throw ReadError(dir.string() + ": missing folder");
  std::vector<Piece> found = find_pieces(dir, name);
  if (found.empty()) throw ReadError((dir / "<start time>" / name).string() + ": missing file");
  std::sort(found.begin(), found.end(), [](const Piece& a, const Piece& b) {
    return a.start != b.start ? a.start < b.start : a.order < b.order;
  });
  std::vector<std::pair<double, Table>> out;
  for (const Piece& f : found) out.emplace_back(f.start, read_table(f.file));
  return out;
}

bool has_file(const fs::path& pp, const std::string& fo, const std::string& name) {
  const fs::path dir = pp / fo;
  return fs::is_directory(dir) && !find_pieces(dir, name).empty();
}

/// The rows of a function object across restarts: pick(table) gives the word
/// offsets wanted from one file (time first) and checks its header. Rows of a
/// file that the next one writes again are dropped: those after the next
/// file's start time and those from its first row on. tol: time resolution.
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

void check_covers(const std::vector<std::vector<double>>& rows, const std::string& what, double every,
                  double end_slack, double end) {
  if (rows.empty()) throw ReadError(what + ": no rows");
  double prev = 0.;
  double k_prev = 0.;
  for (const auto& r : rows) {
    const double k = std::floor(r[0] / every + 0.5);
    if (k - k_prev > 1.) {
      const std::string b = fmt::format(": samples missing between t = {:.6g} s and {:.6g} s", prev, r[0]);
      throw ReadError(what + b);
    }
    prev = r[0];
    k_prev = k;
  }
  if (end - prev > end_slack) {
    const std::string b = fmt::format(": truncated, ends at t = {:.6g} s, the run's endTime is {:.6g} s", prev,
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
    const std::string b = fmt::format(": no row within half a time step of t = {:.10g} s", ts);
    throw ReadError(what + b);
  }
  return *it;
}

/// Scalar entries 'key value;' of an OpenFOAM dictionary (first one of each key).
Entries entries(const fs::path& f) {
  try {
    return foam::read_entries(f);
  } catch (const foam::DictError& e) {
    throw ReadError(e.what());
  }
}
double get(const Entries& e, std::string_view key,
           const fs::path& f) {
  const auto it = e.find(key);
  const auto v = it == e.end() ? std::nullopt : number(it->second);
  if (!v) throw ReadError(f.string() + ": no number for " + std::string(key));
  return *v;
}

/// The numbers of a one-line list entry 'key (a b c);' of an OpenFOAM
/// dictionary (the first line whose first word is key).
std::vector<double> list_entry(const fs::path& f, std::string_view key) {
  std::optional<std::vector<std::string>> w;
  try {
    w = foam::read_list(f, key);
  } catch (const foam::DictError& e) {
    throw ReadError(e.what());
  }
  if (!w) throw ReadError(f.string() + ": no list " + std::string(key));
  std::vector<double> v;
  for (const std::string& x : *w) {
    const auto n = number(x);
    if (!n) throw ReadError(f.string() + ": " + std::string(key) + ": '" + x + "' is not a number");
    v.push_back(*n);
  }
  return v;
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
  return std::strtod(fmt::format("{:.10g}", v).c_str(), nullptr);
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


}  // namespace impact::compare::foam_files

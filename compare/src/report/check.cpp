/// \file check.cpp
#include "impact/compare/check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>
#include <toml++/toml.h>

#include "impact/compare/record.hpp"
#include "impact/scene/format.hpp"

namespace impact::compare {

namespace fs = std::filesystem;

std::size_t Csv::col(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw ReadError(source + ": no column '" + name + "'");
}

double Csv::number(const std::vector<std::string>& row, const std::string& name) const {
  const std::string& s = row[col(name)];
  if (s.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') throw ReadError(source + ": '" + s + "' in column " + name + " is not a number");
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

namespace {

/// Every tolerance is a fraction of p_J (an error or a difference relative to
/// it): above 0, since only an exact match meets 0, and at most 1, since a
/// run with no pressure at all sits 1 from p_J.
constexpr const char* kRange = "allowed (0, 1], a fraction of p_J";

/// A TOML value as the file writes it, for messages.
std::string shown(const toml::node& n) {
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  if (const auto* v = n.as_floating_point()) return number(v->get());
  if (const auto* v = n.as_string()) return "\"" + v->get() + "\"";
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

/// The tolerance at `where` ("FILE: [table] key"): a number in (0, 1].
double limit(const toml::node& n, const std::string& where) {
  const auto v = n.value<double>();
  if (!v || !(n.is_floating_point() || n.is_integer()))
    throw ReadError(where + " = " + shown(n) + ": must be a number, " + kRange);
  if (!(*v > 0. && *v <= 1.)) throw ReadError(where + " = " + shown(n) + ": out of range, " + kRange);
  return *v;
}

/// The tolerance file, read and checked in full before any table is.
struct Tolerances {
  std::vector<double> sts;                                 ///< [very_short] st (empty: every ST)
  std::vector<std::pair<std::string, double>> very_short;  ///< [very_short] sph, foam, sph-foam
  struct Pair {
    std::string window, pair;
    std::optional<double> rms, peak;
  };
  std::vector<Pair> wall_agreement;  ///< [wall_agreement.<window>] <pair> = { rms, peak }
  /// [short_term] impulse, runup, mean (SPH against OpenFOAM, relative) and
  /// mass (OpenFOAM's water-mass drift, relative)
  std::vector<std::pair<std::string, double>> short_term;
  /// [long_term] h1, speed, force (each solver's reflected bore against the
  /// shallow-water jump, relative; rows of the jet regime are not judged on
  /// them) and runup (the largest run-up, SPH against OpenFOAM, relative);
  /// a dam break's folder is judged on none of them
  std::vector<std::pair<std::string, double>> long_term;
};

Tolerances read_tolerances(const fs::path& file) {
  const std::string tf = file.string();
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw ReadError(tf + ": a folder, not a tolerance file");
  if (!fs::exists(file, ec)) throw ReadError(tf + ": cannot open (no such file)");
  toml::table tol;
  try {
    tol = toml::parse_file(tf);
  } catch (const toml::parse_error& e) {
    throw ReadError(tf + ":" + std::to_string(e.source().begin.line) + ":" +
                    std::to_string(e.source().begin.column) + ": TOML syntax error: " + std::string(e.description()));
  }
  for (auto&& [k, v] : tol) {
    const std::string key(k.str());
    if (key != "very_short" && key != "wall_agreement" && key != "short_term" && key != "long_term")
      throw ReadError(tf + ": unknown table [" + key + "] (known: very_short, wall_agreement, short_term, long_term)");
    if (!v.is_table()) throw ReadError(tf + ": " + key + " = " + shown(v) + ": must be a table [" + key + "]");
  }
  if (tol.empty())
    throw ReadError(tf + ": no tolerances (expected [very_short] sph, foam, sph-foam and/or "
                         "[wall_agreement.<window>] <pair> = { rms, peak })");

  Tolerances t;
  if (const toml::table* vs = tol["very_short"].as_table()) {
    const std::string w = tf + ": [very_short] ";
    for (auto&& [key, node] : *vs) {
      const std::string k(key.str());
      if (k == "st") {
        const toml::array* a = node.as_array();
        if (!a) throw ReadError(w + "st = " + shown(node) + ": must be an array of times [s]");
        for (const auto& e : *a) {
          const auto v = e.value<double>();
          if (!v || !(e.is_floating_point() || e.is_integer()) || !(*v > 0.) || !std::isfinite(*v))
            throw ReadError(w + "st: " + shown(e) + ": must be a positive time [s]");
          t.sts.push_back(*v);
        }
      } else if (k == "sph" || k == "foam" || k == "sph-foam") {
        t.very_short.emplace_back(k, limit(node, w + k));
      } else {
        throw ReadError(w + k + ": unknown key (allowed: sph, foam, sph-foam, st)");
      }
    }
    if (t.very_short.empty())
      throw ReadError(tf + ": [very_short]: no tolerance (expected sph, foam and/or sph-foam)");
  }
  if (const toml::table* wa = tol["wall_agreement"].as_table()) {
    if (wa->empty())
      throw ReadError(tf + ": [wall_agreement]: no tolerance (expected [wall_agreement.<window>] <pair> = { rms, peak })");
    for (auto&& [wkey, wnode] : *wa) {
      const std::string win(wkey.str());
      const toml::table* pairs = wnode.as_table();
      if (!pairs)
        throw ReadError(tf + ": [wall_agreement] " + win + " = " + shown(wnode) +
                        ": must be a table of pairs, [wall_agreement." + win + "] <pair> = { rms, peak }");
      const std::string w = tf + ": [wall_agreement." + win + "] ";
      if (pairs->empty()) throw ReadError(tf + ": [wall_agreement." + win + "]: no tolerance (expected <pair> = { rms, peak })");
      for (auto&& [pkey, pnode] : *pairs) {
        const std::string p(pkey.str());
        const toml::table* lims = pnode.as_table();
        if (!lims) throw ReadError(w + p + " = " + shown(pnode) + ": must be { rms = ..., peak = ... }");
        Tolerances::Pair tp{win, p, {}, {}};
        for (auto&& [q, qnode] : *lims) {
          const std::string qs(q.str());
          if (qs == "rms") tp.rms = limit(qnode, w + p + ".rms");
          else if (qs == "peak") tp.peak = limit(qnode, w + p + ".peak");
          else throw ReadError(w + p + "." + qs + ": unknown key (allowed: rms, peak)");
        }
        if (!tp.rms && !tp.peak) throw ReadError(w + p + ": no tolerance (expected rms and/or peak)");
        t.wall_agreement.push_back(std::move(tp));
      }
    }
  }
  // [short_term] and [long_term]: named relative limits
  auto named_limits = [&](const char* table, std::initializer_list<const char*> keys) {
    std::vector<std::pair<std::string, double>> out;
    const toml::table* tt = tol[table].as_table();
    if (!tt) return out;
    std::string allowed;
    for (const char* k : keys) allowed += std::string(allowed.empty() ? "" : ", ") + k;
    const std::string w = tf + ": [" + table + "] ";
    for (auto&& [key, node] : *tt) {
      const std::string k(key.str());
      if (std::none_of(keys.begin(), keys.end(), [&](const char* a) { return k == a; }))
        throw ReadError(w + k + ": unknown key (allowed: " + allowed + ")");
      out.emplace_back(k, limit(node, w + k));
    }
    if (out.empty()) throw ReadError(tf + ": [" + table + "]: no tolerance (expected " + allowed + ")");
    return out;
  };
  t.short_term = named_limits("short_term", {"impulse", "runup", "mean", "mass"});
  t.long_term = named_limits("long_term", {"h1", "speed", "force", "runup"});
  return t;
}

std::string fmt_row(const fs::path& dir, const std::string& table, const std::string& desc) {
  return dir.filename().string() + "/" + table + ": " + desc;
}

}  // namespace

scene::Scene results_scene(const fs::path& dir) {
  const fs::path f = dir / "scene.toml";
  if (!fs::is_regular_file(f)) throw ReadError(f.string() + ": missing (compare report writes it beside the tables)");
  try {
    return scene::load(f, {}, dir.filename().string());
  } catch (const scene::SceneError& e) {
    throw ReadError(f.string() + ": not the scene of a results folder: " + e.what());
  }
}

std::vector<CheckResult> check(const fs::path& tolerances, const std::vector<fs::path>& dirs) {
  const Tolerances tol = read_tolerances(tolerances);
  std::vector<CheckResult> out;
  auto record = [&](std::string what, double value, double lim) {
    out.push_back({std::move(what), value, lim, std::isfinite(value) && value <= lim});
  };

  for (const fs::path& dir : dirs) {
    // A long-term scene's or a tank's folder has long_term.csv and none of
    // the acoustic tables: each table of tolerances applies to the folders
    // that have it.
    const scene::Regime regime = results_scene(dir).regime();
    const bool long_term = regime != scene::Regime::acoustic;
    if (!long_term && !tol.very_short.empty()) {
      const Csv c = read_csv(dir / "very_short.csv");
      auto selected = [&](double st) {
        if (tol.sts.empty()) return true;
        for (double t : tol.sts)
          if (std::abs(t - st) <= 1e-9 * t) return true;
        return false;
      };
      // peak by (solver, c0, st)
      std::map<std::tuple<std::string, double, double>, std::pair<double, double>> peak;
      for (const auto& r : c.rows)
        if (selected(c.number(r, "st")))
          peak[{r[c.col("solver")], c.number(r, "c0"), c.number(r, "st")}] = {c.number(r, "peak_pa"), c.number(r, "pj_pa")};
      for (const auto& [k, lim] : tol.very_short) {
        int n = 0;
        if (k == "sph-foam") {
          for (const auto& [id, sp] : peak) {
            const auto& [solver, c0, st] = id;
            if (solver != "sph") continue;
            const auto fo = peak.find({"foam", c0, st});
            if (fo == peak.end()) continue;
            char d[96];
            std::snprintf(d, sizeof d, "c0 = %g, ST = %g s: |p_sph - p_foam| / p_J", c0, st);
            record(fmt_row(dir, "very_short.csv", d), std::abs(sp.first - fo->second.first) / sp.second, lim);
            ++n;
          }
        } else {  // sph, foam
          for (const auto& r : c.rows) {
            if (r[c.col("solver")] != k || !selected(c.number(r, "st"))) continue;
            char d[96];
            std::snprintf(d, sizeof d, "%s c0 = %g, ST = %g s: |p_p / p_J - 1|", k.c_str(), c.number(r, "c0"), c.number(r, "st"));
            record(fmt_row(dir, "very_short.csv", d), std::abs(c.number(r, "rel_err")), lim);
            ++n;
          }
        }
        if (n == 0) record(fmt_row(dir, "very_short.csv", "no rows for " + k), std::nan(""), lim);
      }
    }
    if (!long_term && !tol.wall_agreement.empty()) {
      const Csv c = read_csv(dir / "wall_agreement.csv");
      for (const auto& tp : tol.wall_agreement) {
        const std::string& w = tp.window;
        const std::string& p = tp.pair;
        int n = 0;
        for (const auto& r : c.rows) {
          if (r[c.col("pair")] != p || r[c.col("window")] != w) continue;
          ++n;
          for (const char* q : {"rms", "peak"}) {
            const std::optional<double>& lim = std::string(q) == "rms" ? tp.rms : tp.peak;
            if (!lim) continue;
            char d[128];
            std::snprintf(d, sizeof d, "c0 = %g, %s, %s window: %s of the bed-probe difference / p_J",
                          c.number(r, "c0"), p.c_str(), w.c_str(), q);
            record(fmt_row(dir, "wall_agreement.csv", d), c.number(r, std::string(q) + "_rel"), *lim);
          }
        }
        if (n == 0) record(fmt_row(dir, "wall_agreement.csv", "no row for " + p + " over the " + w + " window"), std::nan(""), 0.);
      }
    }
    for (const auto& [k, lim] : long_term ? decltype(tol.short_term){} : tol.short_term) {
      auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
      if (k == "impulse") {  // the bed probe (first row), over the longest window
        const Csv c = read_csv(dir / "wall_impulse.csv");
        double win = -1., a = std::nan(""), b = std::nan(""), y = std::nan("");
        for (const auto& r : c.rows) {
          const double yr = c.number(r, "y"), wr = c.number(r, "window_s");
          if (!std::isfinite(yr)) continue;
          if (!std::isfinite(y)) y = yr;
          if (yr == y && wr > win) {
            win = wr;
            a = c.number(r, "sph_pas");
            b = c.number(r, "foam_pas");
          }
        }
        char d[128];
        std::snprintf(d, sizeof d, "bed-probe impulse (y = %g m) over 0-%g s: |I_sph - I_foam| / |I_foam|", y, win);
        record(fmt_row(dir, "wall_impulse.csv", d), rel(a, b), lim);
      } else if (k == "runup") {
        const Csv c = read_csv(dir / "runup.csv");
        if (c.rows.empty()) throw ReadError(c.source + ": no rows");
        const auto& r = c.rows.back();
        char d[128];
        std::snprintf(d, sizeof d, "run-up at t = %g s: |sph - foam| / foam", c.number(r, "t"));
        record(fmt_row(dir, "runup.csv", d), rel(c.number(r, "sph_m"), c.number(r, "foam_m")), lim);
        std::snprintf(d, sizeof d, "run-up two thick at t = %g s: |sph - foam| / foam", c.number(r, "t"));
        record(fmt_row(dir, "runup.csv", d), rel(c.number(r, "sph_thick_m"), c.number(r, "foam_thick_m")), lim);
      } else if (k == "mean") {
        const Csv c = read_csv(dir / "short_term.csv");
        std::map<double, std::pair<double, double>> m;  // st -> (sph, foam)
        for (const auto& r : c.rows) {
          const std::string& sv = r[c.col("solver")];
          if (sv != "sph" && sv != "foam") continue;
          auto& e = m.try_emplace(c.number(r, "st"), std::nan(""), std::nan("")).first->second;
          (sv == "sph" ? e.first : e.second) = c.number(r, "mean_pa");
        }
        if (m.empty()) record(fmt_row(dir, "short_term.csv", "no short-term rows"), std::nan(""), lim);
        else {
          char d[128];
          std::snprintf(d, sizeof d, "mean wall pressure near the still-water level: |sph - foam| / |foam|");
          record(fmt_row(dir, "short_term.csv", d), rel(m.rbegin()->second.first, m.rbegin()->second.second), lim);
        }
      } else {  // mass
        const Csv c = read_csv(dir / "series_foam.csv");
        if (c.rows.size() < 2) throw ReadError(c.source + ": fewer than two rows");
        const double m0 = c.number(c.rows.front(), "water_mass"), m1 = c.number(c.rows.back(), "water_mass");
        char d[128];
        std::snprintf(d, sizeof d, "OpenFOAM water mass at t = %g s against its first sample: relative change",
                      c.number(c.rows.back(), "t"));
        record(fmt_row(dir, "series_foam.csv", d), rel(m1, m0), lim);
      }
    }
    if (long_term && !tol.long_term.empty()) {
      const Csv c = read_csv(dir / "long_term.csv");
      auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
      // A dam break is held to its experiment (dam_break.csv), not to these.
      const bool dam_break = regime == scene::Regime::tank;
      for (const auto& [k, lim] : dam_break ? decltype(tol.long_term){} : tol.long_term) {
        if (k == "runup") {
          double a = std::nan(""), b = std::nan("");
          for (const auto& r : c.rows) (r[c.col("solver")] == "sph" ? a : b) = c.number(r, "runup_m");
          record(fmt_row(dir, "long_term.csv", "largest run-up: |sph - foam| / foam"), rel(a, b), lim);
          continue;
        }
        const char* col = k == "h1" ? "h1_m" : k == "speed" ? "bore_speed_mps" : "wall_force_npm";
        const char* ref = k == "h1" ? "h1_theory_m" : k == "speed" ? "bore_speed_theory_mps" : "ref_force_npm";
        if (c.rows.empty()) record(fmt_row(dir, "long_term.csv", "no rows"), std::nan(""), lim);
        for (const auto& r : c.rows) {
          // the jump's theory is the reflected bore's; a jet is judged on its run-up only
          if (r[c.col("regime")] != "reflected bore") continue;
          const std::string d = r[c.col("solver")] + " " + k + " against the shallow-water jump: |measured / theory - 1|";
          record(fmt_row(dir, "long_term.csv", d), rel(c.number(r, col), c.number(r, ref)), lim);
        }
      }
    }
  }
  return out;
}

}  // namespace impact::compare

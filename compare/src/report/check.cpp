/// \file check.cpp
#include "impact/compare/check.hpp"

#include <fmt/format.h>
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
#include "impact/compare/results.hpp"
#include "impact/scene/format.hpp"

namespace impact::compare {

namespace fs = std::filesystem;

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

namespace {

std::vector<CheckResult> check_folders(const Tolerances& tol, const std::vector<Results>& folders) {
  std::vector<CheckResult> out;
  auto record = [&](std::string what, double value, double lim) {
    out.push_back({std::move(what), value, lim, std::isfinite(value) && value <= lim});
  };
  auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };

  for (const Results& res : folders) {
    const fs::path& dir = res.dir;
    // A long-term scene's or a tank's folder has long_term.csv and none of
    // the acoustic tables: each table of tolerances applies to the folders
    // that have it.
    const scene::Regime regime = res.scene.regime();
    const bool long_term = regime != scene::Regime::acoustic;
    if (!long_term && !tol.very_short.empty()) {
      const auto& rows = res.need(res.very_short, "very_short.csv");
      auto selected = [&](double st) {
        if (tol.sts.empty()) return true;
        for (double t : tol.sts)
          if (std::abs(t - st) <= 1e-9 * t) return true;
        return false;
      };
      // peak by (solver, c0, st)
      std::map<std::tuple<std::string, double, double>, std::pair<double, double>> peak;
      for (const auto& r : rows)
        if (selected(r.st)) peak[{r.solver, r.c0, r.st}] = {r.peak_pa, r.pj_pa};
      for (const auto& [k, lim] : tol.very_short) {
        int n = 0;
        if (k == "sph-foam") {
          for (const auto& [id, sp] : peak) {
            const auto& [solver, c0, st] = id;
            if (solver != "sph") continue;
            const auto fo = peak.find({"foam", c0, st});
            if (fo == peak.end()) continue;
            const std::string d = fmt::format("c0 = {:g}, ST = {:g} s: |p_sph - p_foam| / p_J", c0, st);
            record(fmt_row(dir, "very_short.csv", d), std::abs(sp.first - fo->second.first) / sp.second, lim);
            ++n;
          }
        } else {  // sph, foam
          for (const auto& r : rows) {
            if (r.solver != k || !selected(r.st)) continue;
            const std::string d = fmt::format("{} c0 = {:g}, ST = {:g} s: |p_p / p_J - 1|", k, r.c0, r.st);
            record(fmt_row(dir, "very_short.csv", d), std::abs(r.rel_err), lim);
            ++n;
          }
        }
        if (n == 0) record(fmt_row(dir, "very_short.csv", "no rows for " + k), std::nan(""), lim);
      }
    }
    if (!long_term && !tol.wall_agreement.empty()) {
      const auto& rows = res.need(res.wall_agreement, "wall_agreement.csv");
      for (const auto& tp : tol.wall_agreement) {
        const std::string& w = tp.window;
        const std::string& p = tp.pair;
        int n = 0;
        for (const auto& r : rows) {
          if (r.pair != p || r.window != w) continue;
          ++n;
          for (const bool rms : {true, false}) {
            const std::optional<double>& lim = rms ? tp.rms : tp.peak;
            if (!lim) continue;
            const std::string d = fmt::format("c0 = {:g}, {}, {} window: {} of the bed-probe difference / p_J", r.c0,
                          p, w, rms ? "rms" : "peak");
            record(fmt_row(dir, "wall_agreement.csv", d), rms ? r.rms_rel : r.peak_rel, *lim);
          }
        }
        if (n == 0) record(fmt_row(dir, "wall_agreement.csv", "no row for " + p + " over the " + w + " window"), std::nan(""), 0.);
      }
    }
    for (const auto& [k, lim] : long_term ? decltype(tol.short_term){} : tol.short_term) {
      if (k == "impulse") {  // the bed probe (first row), over the longest window
        double win = -1., a = std::nan(""), b = std::nan(""), y = std::nan("");
        for (const auto& r : res.need(res.wall_impulse, "wall_impulse.csv")) {
          if (!std::isfinite(r.y)) continue;
          if (!std::isfinite(y)) y = r.y;
          if (r.y == y && r.window_s > win) {
            win = r.window_s;
            a = r.sph.value_or(std::nan(""));
            b = r.foam.value_or(std::nan(""));
          }
        }
        const std::string d = fmt::format("bed-probe impulse (y = {:g} m) over 0-{:g} s: |I_sph - I_foam| / |I_foam|", y, win);
        record(fmt_row(dir, "wall_impulse.csv", d), rel(a, b), lim);
      } else if (k == "runup") {
        const ShortTermSeries& S = res.need(res.runup, "runup.csv");
        if (S.t.empty()) throw ReadError((dir / "runup.csv").string() + ": no rows");
        std::string d = fmt::format("run-up at t = {:g} s: |sph - foam| / foam", S.t.back());
        record(fmt_row(dir, "runup.csv", d), rel(S.sph_runup.back(), S.foam_runup.back()), lim);
        d = fmt::format("run-up two thick at t = {:g} s: |sph - foam| / foam", S.t.back());
        record(fmt_row(dir, "runup.csv", d), rel(S.sph_runup_thick.back(), S.foam_runup_thick.back()), lim);
      } else if (k == "mean") {
        std::map<double, std::pair<double, double>> m;  // st -> (sph, foam)
        for (const auto& r : res.need(res.short_term, "short_term.csv")) {
          if (r.solver != "sph" && r.solver != "foam") continue;
          auto& e = m.try_emplace(r.st, std::nan(""), std::nan("")).first->second;
          (r.solver == "sph" ? e.first : e.second) = r.mean_pa.value_or(std::nan(""));
        }
        if (m.empty()) record(fmt_row(dir, "short_term.csv", "no short-term rows"), std::nan(""), lim);
        else {
          const std::string d = "mean wall pressure near the still-water level: |sph - foam| / |foam|";
          record(fmt_row(dir, "short_term.csv", d), rel(m.rbegin()->second.first, m.rbegin()->second.second), lim);
        }
      } else if (!res.foam_series) {  // mass, of a folder without an OpenFOAM run (./Allrun --sph-only)
        record(fmt_row(dir, "series_foam.csv", "OpenFOAM water mass: no OpenFOAM run in this folder"),
               std::nan(""), lim);
      } else {  // mass
        const Record& s = *res.foam_series;
        if (s.t.size() < 2) throw ReadError(s.source + ": fewer than two rows");
        if (s.water_mass.size() != s.t.size()) throw ReadError(s.source + ": no column 'water_mass'");
        const std::string d = fmt::format("OpenFOAM water mass at t = {:g} s against its first sample: relative change",
                      s.t.back());
        record(fmt_row(dir, "series_foam.csv", d), rel(s.water_mass.back(), s.water_mass.front()), lim);
      }
    }
    if (long_term && !tol.long_term.empty()) {
      const auto& rows = res.need(res.long_term, "long_term.csv");
      // A dam break is held to its experiment (dam_break.csv), not to these.
      const bool dam_break = regime == scene::Regime::tank;
      for (const auto& [k, lim] : dam_break ? decltype(tol.long_term){} : tol.long_term) {
        if (k == "runup") {
          double a = std::nan(""), b = std::nan("");
          for (const auto& r : rows) (r.solver == "sph" ? a : b) = r.runup_m.value_or(std::nan(""));
          record(fmt_row(dir, "long_term.csv", "largest run-up: |sph - foam| / foam"), rel(a, b), lim);
          continue;
        }
        if (rows.empty()) record(fmt_row(dir, "long_term.csv", "no rows"), std::nan(""), lim);
        for (const auto& r : rows) {
          // the jump's theory is the reflected bore's; a jet is judged on its run-up only
          if (r.regime != "reflected bore") continue;
          const double measured = (k == "h1" ? r.h1_m : k == "speed" ? r.bore_speed_mps : r.wall_force_npm)
                                      .value_or(std::nan(""));
          const double theory = k == "h1" ? r.h1_theory_m : k == "speed" ? r.bore_speed_theory_mps : r.ref_force_npm;
          const std::string d = r.solver + " " + k + " against the shallow-water jump: |measured / theory - 1|";
          record(fmt_row(dir, "long_term.csv", d), rel(measured, theory), lim);
        }
      }
    }
  }
  return out;
}

}  // namespace

std::vector<CheckResult> check(const fs::path& tolerances, const std::vector<fs::path>& dirs) {
  const Tolerances tol = read_tolerances(tolerances);  // the tolerance file first: its errors name it
  std::vector<Results> folders;
  for (const fs::path& d : dirs) folders.push_back(read_results(d));
  return check_folders(tol, folders);
}

std::vector<CheckResult> check_results(const fs::path& tolerances, const std::vector<Results>& folders) {
  return check_folders(read_tolerances(tolerances), folders);
}

}  // namespace impact::compare

/// \file check.cpp
#include "impact/compare/check.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <toml++/toml.h>

#include "impact/compare/record.hpp"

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

double limit(const toml::node& n, const std::string& where) {
  if (auto v = n.value<double>(); v && *v >= 0.) return *v;
  throw ReadError(where + ": expected a non-negative number");
}

std::string fmt_row(const fs::path& dir, const std::string& table, const std::string& desc) {
  return dir.filename().string() + "/" + table + ": " + desc;
}

}  // namespace

std::vector<CheckResult> check(const fs::path& tolerances, const std::vector<fs::path>& dirs) {
  toml::table tol;
  try {
    tol = toml::parse_file(tolerances.string());
  } catch (const toml::parse_error& e) {
    throw ReadError(tolerances.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                    std::string(e.description()));
  }
  const std::string tf = tolerances.string();
  for (auto&& [k, v] : tol)
    if (k != "very_short" && k != "wall_agreement")
      throw ReadError(tf + ": unknown table [" + std::string(k.str()) + "] (known: very_short, wall_agreement)");
  std::vector<CheckResult> out;
  auto record = [&](std::string what, double value, double lim) {
    out.push_back({std::move(what), value, lim, std::isfinite(value) && value <= lim});
  };

  for (const fs::path& dir : dirs) {
    if (const toml::table* vs = tol["very_short"].as_table()) {
      const Csv c = read_csv(dir / "very_short.csv");
      // Optional selection of the STs to check: st = [3e-4, 5e-4]
      std::vector<double> sts;
      if (const toml::node* sn = vs->get("st")) {
        const toml::array* a = sn->as_array();
        if (!a) throw ReadError(tf + ": very_short.st must be an array of times");
        for (const auto& e : *a) {
          const auto v = e.value<double>();
          if (!v) throw ReadError(tf + ": very_short.st must hold numbers");
          sts.push_back(*v);
        }
      }
      auto selected = [&](double st) {
        if (sts.empty()) return true;
        for (double t : sts)
          if (std::abs(t - st) <= 1e-9 * t) return true;
        return false;
      };
      // peak by (solver, c0, st)
      std::map<std::tuple<std::string, double, double>, std::pair<double, double>> peak;
      for (const auto& r : c.rows)
        if (selected(c.number(r, "st")))
          peak[{r[c.col("solver")], c.number(r, "c0"), c.number(r, "st")}] = {c.number(r, "peak_pa"), c.number(r, "pj_pa")};
      for (auto&& [key, node] : *vs) {
        const std::string k(key.str());
        if (k == "st") continue;
        const double lim = limit(node, tf + ": very_short." + k);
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
        } else if (k == "sph" || k == "foam") {
          for (const auto& r : c.rows) {
            if (r[c.col("solver")] != k || !selected(c.number(r, "st"))) continue;
            char d[96];
            std::snprintf(d, sizeof d, "%s c0 = %g, ST = %g s: |p_p / p_J - 1|", k.c_str(), c.number(r, "c0"), c.number(r, "st"));
            record(fmt_row(dir, "very_short.csv", d), std::abs(c.number(r, "rel_err")), lim);
            ++n;
          }
        } else {
          throw ReadError(tf + ": unknown key very_short." + k + " (known: sph, foam, sph-foam)");
        }
        if (n == 0) record(fmt_row(dir, "very_short.csv", "no rows for " + k), std::nan(""), lim);
      }
    }
    if (const toml::table* wa = tol["wall_agreement"].as_table()) {
      const Csv c = read_csv(dir / "wall_agreement.csv");
      for (auto&& [wkey, wnode] : *wa) {
        const std::string w(wkey.str());
        const toml::table* pairs = wnode.as_table();
        if (!pairs) throw ReadError(tf + ": wall_agreement." + w + " must be a table of pairs");
        for (auto&& [pkey, pnode] : *pairs) {
          const std::string p(pkey.str());
          const toml::table* lims = pnode.as_table();
          if (!lims) throw ReadError(tf + ": wall_agreement." + w + "." + p + " must be { rms = ..., peak = ... }");
          int n = 0;
          for (const auto& r : c.rows) {
            if (r[c.col("pair")] != p || r[c.col("window")] != w) continue;
            ++n;
            for (const char* q : {"rms", "peak"}) {
              const toml::node* ln = lims->get(q);
              if (!ln) continue;
              const double lim = limit(*ln, tf + ": wall_agreement." + w + "." + p + "." + q);
              char d[128];
              std::snprintf(d, sizeof d, "c0 = %g, %s, %s window: %s of the bed-probe difference / p_J",
                            c.number(r, "c0"), p.c_str(), w.c_str(), q);
              record(fmt_row(dir, "wall_agreement.csv", d), c.number(r, std::string(q) + "_rel"), lim);
            }
          }
          if (n == 0) record(fmt_row(dir, "wall_agreement.csv", "no row for " + p + " over the " + w + " window"), std::nan(""), 0.);
          for (auto&& [q, _] : *lims)
            if (q != "rms" && q != "peak")
              throw ReadError(tf + ": wall_agreement." + w + "." + p + ": unknown key " + std::string(q.str()));
        }
      }
    }
  }
  return out;
}

}  // namespace impact::compare

/// \file scene.cpp
/// \brief Scene parsing and validation (toml++).
#include "impact/scene/scene.hpp"

#include "impact/scene/format.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

namespace impact::scene {

namespace {

std::string fmt(double v) { return number(v); }

/// Reads one table, remembering which keys it consumed so the rest can be
/// reported as unknown.
class TableReader {
 public:
  TableReader(const toml::table* t, std::string file, std::string table)
      : t_(t), file_(std::move(file)), table_(std::move(table)) {}

  [[nodiscard]] std::string where(const std::string& key) const {
    return file_ + ": [" + table_ + "] " + key;
  }

  template <class T>
  bool get(const std::string& key, T& out) {
    used_.insert(key);
    if (!t_) return false;
    const toml::node* n = t_->get(key);
    if (!n) return false;
    if constexpr (std::is_same_v<T, bool>) {
      auto v = n->value_exact<bool>();
      if (!v) fail(key, "must be true or false");
      out = *v;
    } else if constexpr (std::is_same_v<T, int>) {
      auto v = n->value_exact<int64_t>();
      if (!v) fail(key, "must be an integer");
      out = static_cast<int>(*v);
    } else if constexpr (std::is_same_v<T, double>) {
      auto v = n->value<double>();  // integers are accepted as reals
      if (!v || !(n->is_floating_point() || n->is_integer())) fail(key, "must be a number");
      out = *v;
    } else if constexpr (std::is_same_v<T, std::string>) {
      auto v = n->value_exact<std::string>();
      if (!v) fail(key, "must be a string");
      out = *v;
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      const toml::array* a = n->as_array();
      if (!a) fail(key, "must be an array of numbers");
      out.clear();
      for (const auto& e : *a) {
        auto v = e.value<double>();
        if (!v || !(e.is_floating_point() || e.is_integer())) fail(key, "must be an array of numbers");
        out.push_back(*v);
      }
    }
    return true;
  }

  /// A string key naming one of `options` (by their to_string names); true when the key is there.
  template <class E>
  bool choice(const std::string& key, E& out, std::initializer_list<E> options) {
    std::string name = to_string(out);
    if (!get(key, name)) return false;
    std::string allowed;
    for (const E o : options) {
      if (name == to_string(o)) {
        out = o;
        return true;
      }
      allowed += std::string(allowed.empty() ? "" : " or ") + "\"" + to_string(o) + "\"";
    }
    throw SceneError(where(key) + " = \"" + name + "\": allowed " + allowed);
  }

  template <class T>
  void require(const std::string& key, T& out) {
    if (!get(key, out)) throw SceneError(where(key) + ": missing (required key)");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw SceneError(where(key) + ": " + why);
  }

  void reject_unknown() const {
    if (!t_) return;
    for (const auto& [k, v] : *t_) {
      const std::string key(k.str());
      if (!used_.count(key)) {
        std::string allowed;
        for (const auto& u : used_) allowed += (allowed.empty() ? "" : ", ") + u;
        throw SceneError(file_ + ": [" + table_ + "] " + key + ": unknown key (allowed: " +
                         allowed + ")");
      }
    }
  }

 private:
  const toml::table* t_;
  std::string file_;
  std::string table_;
  std::set<std::string> used_;
};

void check_range(const std::string& where, double v, double lo, double hi, bool lo_open = true) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok) {
    throw SceneError(where + " = " + fmt(v) + ": out of range, allowed " +
                     (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]");
  }
}

void check_multiple(const std::string& where, double v, double d0, const std::string& what) {
  const double n = v / d0;
  if (std::abs(n - std::round(n)) > 1e-6 * std::max(1., n)) {
    throw SceneError(where + " = " + fmt(v) + ": must be a whole multiple of " + what + " = " +
                     fmt(d0) + " (the particle lattice fills it exactly)");
  }
}

}  // namespace

void validate(const Scene& s) {
  const std::string f = s.source;
  auto w = [&](const char* table, const char* key) { return f + ": [" + table + "] " + key; };
  check_range(w("geometry", "h0"), s.geometry.h0, 0., 100.);
  check_range(w("geometry", "v0"), s.geometry.v0, 0., 1e3, false);
  check_range(w("geometry", "L"), s.geometry.L, 0., 1e4);
  check_range(w("geometry", "height"), s.geometry.height, s.geometry.h0, 1e3);
  check_range(w("geometry", "column"), s.geometry.water_length(), 0., s.geometry.L);
  check_range(w("fluid", "rho0"), s.fluid.rho0, 0., 1e5);
  check_range(w("fluid", "nu"), s.fluid.nu, 0., 1., false);
  check_range(w("fluid", "g"), s.fluid.g, 0., 100., false);
  check_range(w("fluid", "c0"), s.fluid.c0, 0., 1e4);
  check_range(w("fluid", "gamma"), s.fluid.gamma, 1., 20., false);
  check_range(w("fluid", "p_atm"), s.fluid.p_atm, 0., 1e8);
  check_range(w("fluid", "p_vapour"), s.fluid.p_vapour, 0., s.fluid.p_atm, false);
  // Below 2 v0 the impact is near-sonic and the model's meaning ends; between
  // 2 and 10 v0 the runs are allowed so that the stability study can map them.
  if (s.fluid.c0 < 2. * s.geometry.v0) {
    throw SceneError(w("fluid", "c0") + " = " + fmt(s.fluid.c0) +
                     ": must be at least 2 v0 = " + fmt(2. * s.geometry.v0) +
                     " for a weakly compressible model (10 v0 or more keeps the density within about 1 %)");
  }
  check_range(w("sph", "d0"), s.sph.d0, 0., s.geometry.h0 / 4.);
  check_range(w("sph", "h_over_d0"), s.sph.h_over_d0, 0.5, 3.);
  check_range(w("sph", "xi"), s.sph.xi, 0., 2., false);
  check_range(w("sph", "cfl"), s.sph.cfl, 0., 2.);  // above 1 only for the stability study to map
  check_range(w("sph", "lj_D"), s.sph.lj_D, 0., 1e6, false);
  check_range(w("sph", "riemann_eta"), s.sph.riemann_eta, 0., 1e3, false);
  // the solver makes no pair pass for it (a scene built in code is checked here too)
  if (s.sph.riemann_reconstruction && s.sph.front != Front::riemann && !s.sph.riemann_continuity) {
    throw SceneError(w("sph", "riemann_reconstruction") +
                     ": selects nothing without front = \"riemann\" or riemann_continuity = true");
  }
  if (s.sph.lj_p1 <= s.sph.lj_p2 || s.sph.lj_p2 < 1 || s.sph.lj_p1 > 24) {
    throw SceneError(w("sph", "lj_p1") + " = " + std::to_string(s.sph.lj_p1) + ", lj_p2 = " +
                     std::to_string(s.sph.lj_p2) + ": need 1 <= lj_p2 < lj_p1 <= 24");
  }
  if (s.sph.threads < 0 || s.sph.threads > 1024) {
    throw SceneError(w("sph", "threads") + " = " + std::to_string(s.sph.threads) +
                     ": out of range, allowed [0, 1024]");
  }
  check_multiple(w("geometry", "L"), s.geometry.L, s.sph.d0, "[sph] d0");
  check_multiple(w("geometry", "h0"), s.geometry.h0, s.sph.d0, "[sph] d0");
  check_multiple(w("geometry", "column"), s.geometry.water_length(), s.sph.d0, "[sph] d0");
  check_range(w("run", "end_time"), s.run.end_time, 0., 1e3);
  for (double t : s.run.snapshot_times) check_range(w("run", "snapshot_times"), t, 0., s.run.end_time);
  if (!std::is_sorted(s.run.snapshot_times.begin(), s.run.snapshot_times.end())) {
    throw SceneError(w("run", "snapshot_times") + ": must be in increasing order");
  }
  if (s.probes.heights.empty()) throw SceneError(w("probes", "heights") + ": must list at least one height");
  for (double y : s.probes.heights) {
    check_range(w("probes", "heights"), y, 0., s.geometry.height, false);
  }
  check_range(w("probes", "interval"), s.probes.interval, 0., s.run.end_time);
  check_range(w("probes", "x_offset"), s.probes.x_offset, 0., s.geometry.L / 2., false);
  check_range(w("probes", "min_kernel_sum"), s.probes.min_kernel_sum, 0., 1.);
  check_range(w("checks", "density_min"), s.checks.density_min, 0., 1.);
  check_range(w("checks", "density_max"), s.checks.density_max, 1., 100.);
  check_range(w("checks", "dt_min"), s.checks.dt_min, 0., 1., false);
  check_range(w("checks", "pair_min"), s.checks.pair_min, 0., 1., false);
  check_range(w("checks", "courant_max"), s.checks.courant_max, 0., 100.);
  check_range(w("checks", "pressure_max"), s.checks.pressure_max, 0., 1e3);
  check_range(w("foam", "cell"), s.foam.cell, 0., s.geometry.h0 / 2.);
  check_range(w("foam", "dt"), s.foam.dt, 0., s.run.end_time, false);
  if (s.foam.wall_ramp_cells < 0 || s.foam.wall_ramp_cells > 20) {
    throw SceneError(w("foam", "wall_ramp_cells") + " = " + std::to_string(s.foam.wall_ramp_cells) +
                     ": out of range, allowed 0 to 20 cells");
  }
  for (double x : s.probes.gauges) check_range(w("probes", "gauges"), x, 0., s.geometry.L);
  check_range(w("foam", "courant"), s.foam.courant, 0., 5.);
  check_range(w("foam", "p_tolerance"), s.foam.p_tolerance, 0., 1e-2, false);
  if (s.foam.correctors < 0 || s.foam.correctors > 10) {
    throw SceneError(w("foam", "correctors") + " = " + std::to_string(s.foam.correctors) +
                     ": out of range, allowed 0 (the case's own) to 10");
  }
  if (s.physics.inflow && s.sph.boundary == Boundary::paper) {
    throw SceneError(w("physics", "inflow") + " = true: needs [sph] boundary = \"adami\" or \"riemann\" "
                     "(the paper's boundary has no inflow)");
  }
  if (s.physics.compressible && !(s.geometry.v0 > 0.)) {
    throw SceneError(w("geometry", "v0") + " = " + fmt(s.geometry.v0) + ": a compressible scene is the acoustic "
                     "impact and needs v0 > 0 (water let go at rest, a dam break, runs with compressible = false)");
  }
  if (s.physics.inflow && s.geometry.tank()) {
    throw SceneError(w("geometry", "back") + " = \"wall\" with [physics] inflow = true: the inflow feeds the "
                     "channel through x = 0, which a back wall closes");
  }
  if (!s.physics.compressible && s.physics.pressure_floor) {
    throw SceneError(w("physics", "pressure_floor") +
                     " = true with compressible = false: an incompressible flow has no cavitation floor");
  }
  if (s.experiment.name != ExperimentName::none && !s.geometry.tank()) {
    throw SceneError(w("experiment", "name") + " = \"" + to_string(s.experiment.name) +
                     "\": the experiments are dam breaks in a tank, which needs [geometry] back = \"wall\"");
  }
}

Scene parse(const std::string& text, const std::string& source, const std::string& name) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ":" << e.source().begin.column
       << ": TOML syntax error: " << e.description();
    throw SceneError(os.str());
  }

  Scene s;
  s.name = name;
  s.source = source;
  s.text = text;

  static const std::set<std::string> tables = {"geometry", "fluid",  "physics", "sph",       "run",
                                               "probes",   "checks", "foam",    "experiment"};
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (key == "title") {
      if (!v.is_string()) throw SceneError(source + ": title: must be a string");
      s.title = *v.value<std::string>();
      continue;
    }
    if (!tables.count(key)) {
      throw SceneError(source + ": [" + key +
                       "]: unknown table (allowed: title, geometry, fluid, physics, sph, run, "
                       "probes, checks, foam, experiment)");
    }
    if (!v.is_table()) throw SceneError(source + ": " + key + ": must be a table");
  }
  auto table = [&](const char* n) { return root.get_as<toml::table>(n); };

  {
    TableReader r(table("geometry"), source, "geometry");
    if (!table("geometry")) throw SceneError(source + ": [geometry]: missing (required table)");
    r.require("h0", s.geometry.h0);
    r.require("v0", s.geometry.v0);
    r.require("L", s.geometry.L);
    s.geometry.height = 2. * s.geometry.h0;  // unless set
    r.get("height", s.geometry.height);
    if (r.get("column", s.geometry.column) && !(s.geometry.column > 0.))  // unset: the whole bed
      check_range(source + ": [geometry] column", s.geometry.column, 0., s.geometry.L);
    r.choice("back", s.geometry.back, {BackEnd::open, BackEnd::wall});
    r.reject_unknown();
  }
  {
    TableReader r(table("fluid"), source, "fluid");
    if (!table("fluid")) throw SceneError(source + ": [fluid]: missing (required table)");
    r.require("rho0", s.fluid.rho0);
    r.require("c0", s.fluid.c0);
    r.get("nu", s.fluid.nu);
    r.get("g", s.fluid.g);
    r.get("gamma", s.fluid.gamma);
    r.get("p_atm", s.fluid.p_atm);
    r.get("p_vapour", s.fluid.p_vapour);
    r.reject_unknown();
  }
  {
    TableReader r(table("physics"), source, "physics");
    r.get("gravity", s.physics.gravity);
    r.get("viscosity", s.physics.viscosity);
    r.get("density_diffusion", s.physics.density_diffusion);
    r.get("lennard_jones", s.physics.lennard_jones);
    r.get("inflow", s.physics.inflow);
    r.get("compressible", s.physics.compressible);
    r.get("pressure_floor", s.physics.pressure_floor);
    r.get("shifting", s.physics.shifting);
    r.reject_unknown();
  }
  {
    TableReader r(table("sph"), source, "sph");
    r.get("d0", s.sph.d0);
    r.get("h_over_d0", s.sph.h_over_d0);
    r.get("xi", s.sph.xi);
    r.get("diffusion_hydrostatic", s.sph.diffusion_hydrostatic);
    r.get("cfl", s.sph.cfl);
    s.sph.lj_D = 5. * s.fluid.g * s.geometry.h0;  // the paper's choice unless set
    r.get("lj_D", s.sph.lj_D);
    r.get("lj_p1", s.sph.lj_p1);
    r.get("lj_p2", s.sph.lj_p2);
    r.get("riemann_eta", s.sph.riemann_eta);
    r.get("threads", s.sph.threads);
    r.choice("boundary", s.sph.boundary, {Boundary::paper, Boundary::adami, Boundary::riemann});
    r.get("riemann_continuity", s.sph.riemann_continuity);
    r.choice("front", s.sph.front, {Front::none, Front::riemann});
    r.get("riemann_reconstruction", s.sph.riemann_reconstruction);
    r.choice("kernel", s.sph.kernel, {SmoothingKernel::cubic_spline, SmoothingKernel::wendland});
    if (r.choice("shifting_scope", s.sph.shifting_scope, {ShiftingScope::tension, ShiftingScope::all}) &&
        !s.physics.shifting)
      r.fail("shifting_scope", "selects nothing without [physics] shifting = true");
    r.reject_unknown();
  }
  {
    TableReader r(table("run"), source, "run");
    if (!table("run")) throw SceneError(source + ": [run]: missing (required table)");
    r.require("end_time", s.run.end_time);
    r.get("snapshot_times", s.run.snapshot_times);
    r.reject_unknown();
  }
  {
    TableReader r(table("probes"), source, "probes");
    if (!table("probes")) throw SceneError(source + ": [probes]: missing (required table)");
    r.require("heights", s.probes.heights);
    r.get("interval", s.probes.interval);
    r.get("x_offset", s.probes.x_offset);
    r.get("min_kernel_sum", s.probes.min_kernel_sum);
    r.get("gauges", s.probes.gauges);
    r.reject_unknown();
  }
  {
    TableReader r(table("checks"), source, "checks");
    r.get("density_min", s.checks.density_min);
    r.get("density_max", s.checks.density_max);
    r.get("dt_min", s.checks.dt_min);
    r.get("pair_min", s.checks.pair_min);
    r.choice("escape", s.checks.escape, {Escape::stop, Escape::remove});
    r.get("courant_max", s.checks.courant_max);
    r.get("pressure_max", s.checks.pressure_max);
    r.reject_unknown();
  }
  {
    TableReader r(table("foam"), source, "foam");
    r.get("cell", s.foam.cell);
    r.get("dt", s.foam.dt);
    r.get("wall_ramp_cells", s.foam.wall_ramp_cells);
    r.get("p_tolerance", s.foam.p_tolerance);
    r.get("correctors", s.foam.correctors);
    r.choice("ddt", s.foam.ddt, {TimeScheme::euler, TimeScheme::crank_nicolson});
    if (r.get("courant", s.foam.courant) && s.physics.compressible)
      r.fail("courant", "is interFoam's adaptive step; compressibleInterFoam runs at [foam] dt "
                        "(set [physics] compressible = false for an adaptive step)");
    r.reject_unknown();
  }
  if (const toml::table* t = table("experiment")) {  // a dam break held to measurements
    TableReader r(t, source, "experiment");
    if (!r.choice("name", s.experiment.name, {ExperimentName::martin_moyce, ExperimentName::lobovsky}))
      r.fail("name", "missing (required key: \"martin-moyce\" or \"lobovsky\")");
    r.reject_unknown();
  }
  validate(s);
  return s;
}

Scene load(const std::filesystem::path& path, const std::vector<std::string>& overrides,
           const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path.string() + ": cannot open scene file");
  std::ostringstream os;
  os << in.rdbuf();
  const std::string text = os.str();
  const std::string stem = name.empty() ? path.stem().string() : name;
  // The file as written must be a valid scene on its own: an override may
  // change a value, never make a broken file pass.
  Scene as_written = parse(text, path.string(), stem);
  if (overrides.empty()) return as_written;
  Scene s = parse(apply_overrides(text, path.string(), overrides),
                  path.string() + " (with --set overrides)", stem);
  s.source = path.string();
  return s;
}

}  // namespace impact::scene

namespace impact::scene {

std::string apply_overrides(const std::string& text, const std::string& source,
                            const std::vector<std::string>& overrides) {
  if (overrides.empty()) return text;
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw SceneError(source + ": TOML syntax error: " + std::string(e.description()));
  }
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const auto dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
      throw SceneError("override '" + o + "': expected table.key=value");
    }
    const std::string table = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1);
    toml::table parsed;
    try {
      parsed = toml::parse(std::string_view("v = " + o.substr(eq + 1)), std::string_view("override"));
    } catch (const toml::parse_error& e) {
      throw SceneError("override '" + o + "': value is not TOML: " + std::string(e.description()));
    }
    if (!root.contains(table)) root.insert(table, toml::table{});
    toml::table* t = root.get_as<toml::table>(table);
    if (!t) throw SceneError("override '" + o + "': " + table + " is not a table");
    t->insert_or_assign(key, *parsed.get("v"));
  }
  std::ostringstream os;
  os << "# " << source << " with overrides:";
  for (const auto& o : overrides) os << " " << o;
  os << "\n" << root << "\n";
  return os.str();
}

}  // namespace impact::scene

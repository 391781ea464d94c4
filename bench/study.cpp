/// \file study.cpp
/// \brief The speed/accuracy study: runs both solvers over the knobs of a
///        plan (bench/study.toml), measures each run against the analytic
///        references, and writes the trade, the convergence orders, the cost
///        of each physics term and the stability map.
///
///   study --plan FILE --out DIR [--quick] [--budget S] [--np N] [--dry-run]
/// Exit: 0 done; 1 a run hung or a finished run could not be read (the
/// tables are written all the same), or a run could not be started; 2 a bad
/// command line; 4 a plan that cannot be read or makes no sense.
///
/// The whole budget is stated before the first run (a CT estimate per run
/// from the scene's particle or cell count and its step estimate); runs
/// beyond it are skipped and listed. A run already in DIR/runs/ with the same
/// scene text and settings is kept. Each run is the solver's own command
/// (`sph run`, foam_case/Allrun), so a run that fails is stopped by the
/// solver's own checks; the study records which check fired and when. A run
/// that neither finishes nor stops on a check is killed at 5 x its estimate
/// + 2 min and recorded as "hung" (a bug of the solver, not a result).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <toml++/toml.h>

#include "impact/compare/figures.hpp"
#include "impact/compare/foam_reader.hpp"
#include "impact/compare/record.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/exit_codes.hpp"
#include "impact/scene/format.hpp"
#include "impact/scene/scene.hpp"

namespace fs = std::filesystem;
using impact::number;

namespace {

// CT per particle-step (SPH, 2 threads) and per cell-step (OpenFOAM, 2
// ranks) on the 2-core machine, from the full ./Allrun runs; the estimate of
// an OpenFOAM run adds its set-up (mesh, fields, decomposition).
constexpr double kSphPerParticleStep = 2.5e-7;
constexpr double kFoamPerCellStep = 1.0e-6;
constexpr double kInterFoamPerCellStep = 1.5e-6;
constexpr double kFoamSetup = 6.;

std::atomic<bool> g_interrupted{false};

/// One run of the plan.
struct Run {
  std::string group, label, solver, term, kind, knob;
  fs::path scene;
  std::vector<std::string> sets;  ///< every override, the term's included
  std::optional<double> value;    ///< the knob's value (as the plan writes it), for sweeps
  double resolution = 0.;         ///< d0 or cell [m]
  double end_time = 0.;           ///< the run's end (ST) [s]
  double cells_over_h0 = 0.;      ///< OpenFOAM: cells over the still-water depth
  double est_s = 0.;
  std::string stamp;  ///< what the run depends on (scene text, solver, settings)
  fs::path dir;
  std::string refused;  ///< the scene's refusal, when it does not load
};

/// What became of a run.
struct Outcome {
  std::string state = "not run";  ///< ok, failed, refused, hung, skipped, not run
  double ct_s = 0.;
  std::string detail;
};

/// One measured figure of a run against its reference.
struct Metric {
  std::string name;
  double value = 0., reference = 0., error = 0.;  ///< error: value / reference - 1 (or an RMS over p_J)
  std::string against;                            ///< the reference, in words
};

struct Group {
  std::string name, solver, term, kind, knob, unit;
  bool convergence = false, until_failure = false;
  std::vector<std::size_t> runs;  ///< indices into the plan's runs
};

struct Plan {
  std::vector<Run> runs;
  std::vector<Group> groups;
  double budget_s = 0.;
};

std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_';
  return o;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream b;
  b << f.rdbuf();
  return b.str();
}

std::string hex(std::size_t h) {
  char b[32];
  std::snprintf(b, sizeof b, "%016zx", h);
  return b;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

/// A plan that cannot be read or makes no sense (exit 4, bad input).
struct PlanError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void plan_error(const fs::path& plan, const std::string& what) {
  throw PlanError(plan.string() + ": " + what);
}

/// The overrides a term adds: the very short term ends at 1.45 h0/c0 of the
/// run's own c0, its field peak read at 0.84 h0/c0; the short term runs to
/// 0.01 s; the long term keeps the scene's end.
std::vector<std::string> term_sets(const std::string& term, const impact::scene::Scene& s) {
  const double tA = s.acoustic_time();
  if (term == "very_short")
    return {"run.end_time=" + number(1.45 * tA, 6), "run.snapshot_times=[" + number(0.84 * tA, 6) + "]"};
  if (term == "short")
    return {"run.end_time=0.01",
            "run.snapshot_times=[" + (0.84 * tA < 0.01 ? number(0.84 * tA, 6) + ", " : std::string{}) + "0.01]"};
  return {};
}

double estimate(const Run& r, const impact::scene::Scene& s) {
  if (r.solver == "sph") {
    const double n = static_cast<double>(s.sph_particle_count() + s.sph_inflow_count());
    return n * (s.run.end_time / s.sph_dt_estimate()) * kSphPerParticleStep + 1.;
  }
  const double cells = (s.geometry.L / s.foam.cell) * (s.geometry.height / s.foam.cell);
  if (s.physics.compressible) return cells * (s.run.end_time / s.foam_dt()) * kFoamPerCellStep + kFoamSetup;
  // interFoam: graded rows above the water, the step from maxCo on the
  // fastest water (about 2 sqrt(g h0) + 2.5 v0 in the run-up)
  const double u = 2. * std::sqrt(s.fluid.g * s.geometry.h0) + 2.5 * s.geometry.v0;
  return 0.7 * cells * (s.run.end_time / (s.foam.courant * s.foam.cell / u)) * kInterFoamPerCellStep + kFoamSetup;
}

Plan read_plan(const fs::path& file, const fs::path& out, bool quick, std::optional<double> budget) {
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    plan_error(file, std::string("TOML error: ") + std::string(e.description()));
  }
  Plan p;
  const double b = t["budget"][quick ? "quick_s" : "full_s"].value_or(-1.);
  if (b <= 0.) plan_error(file, std::string("[budget] ") + (quick ? "quick_s" : "full_s") + " missing or not positive");
  p.budget_s = budget.value_or(b);
  const auto* groups = t["group"].as_array();
  if (!groups || groups->empty()) plan_error(file, "no [[group]]");
  auto strings = [&](const toml::node_view<const toml::node> n, const std::string& where) {
    std::vector<std::string> v;
    if (!n) return v;
    const auto* a = n.as_array();
    if (!a) plan_error(file, where + ": expected a list of strings");
    for (const auto& e : *a) {
      if (!e.is_string()) plan_error(file, where + ": expected a list of strings");
      v.push_back(*e.value<std::string>());
    }
    return v;
  };
  for (const auto& gn : *groups) {
    const auto* gt = gn.as_table();
    if (!gt) plan_error(file, "[[group]] is not a table");
    const toml::node_view<const toml::node> g{gt};
    Group G;
    G.name = g["name"].value_or(std::string{});
    const std::string where = "group '" + G.name + "'";
    G.solver = g["solver"].value_or(std::string{});
    G.term = g["term"].value_or(std::string{});
    G.kind = g["kind"].value_or(std::string{});
    G.knob = g["knob"].value_or(std::string{});
    G.unit = g["unit"].value_or(std::string{});
    G.convergence = g["convergence"].value_or(false);
    G.until_failure = g["until_failure"].value_or(false);
    if (G.name.empty()) plan_error(file, "a [[group]] without a name");
    if (G.solver != "sph" && G.solver != "foam") plan_error(file, where + ": solver must be \"sph\" or \"foam\"");
    if (G.term != "very_short" && G.term != "short" && G.term != "long")
      plan_error(file, where + ": term must be \"very_short\", \"short\" or \"long\"");
    if (G.kind != "trade" && G.kind != "cost" && G.kind != "stability")
      plan_error(file, where + ": kind must be \"trade\", \"cost\" or \"stability\"");
    if (!G.unit.empty() && G.unit != "cell/c0") plan_error(file, where + ": unit must be \"cell/c0\"");
    const fs::path scene = fs::weakly_canonical(file.parent_path() / g["scene"].value_or(std::string{}));
    if (!fs::is_regular_file(scene)) plan_error(file, where + ": no scene file " + scene.string());
    const auto base = strings(g["set"], where + " set");
    const std::string scene_text = read_text(scene);

    // The runs: (label, value, overrides)
    struct Item {
      std::string label;
      std::optional<double> value;
      std::vector<std::string> sets;
    };
    std::vector<Item> items;
    if (const auto* vals = g["values"].as_array()) {
      if (G.knob.empty()) plan_error(file, where + ": values without a knob");
      for (const auto& v : *vals) {
        const auto x = v.value<double>();
        if (!x) plan_error(file, where + ": values must be numbers");
        items.push_back({G.knob + "=" + number(*x, 6), *x, {}});
      }
    } else if (const auto* vars = g["variants"].as_array()) {
      for (const auto& v : *vars) {
        const auto* a = v.as_array();
        if (!a || a->empty() || !(*a)[0].is_string()) plan_error(file, where + ": a variant is [label, sets...]");
        Item it{*(*a)[0].value<std::string>(), std::nullopt, {}};
        for (std::size_t k = 1; k < a->size(); ++k) {
          if (!(*a)[k].is_string()) plan_error(file, where + ": a variant's sets are strings");
          it.sets.push_back(*(*a)[k].value<std::string>());
        }
        items.push_back(std::move(it));
      }
    } else {
      plan_error(file, where + ": neither values nor variants");
    }
    if (quick) {
      std::vector<Item> kept;
      if (const auto* q = g["quick"].as_array()) {
        for (const auto& e : *q)
          for (const auto& it : items)
            if ((e.is_number() && it.value && std::abs(*it.value - *e.value<double>()) < 1e-12 * std::abs(*it.value)) ||
                (e.is_string() && it.label == *e.value<std::string>()))
              kept.push_back(it);
      }
      items = std::move(kept);
    }
    for (const auto& it : items) {
      Run r;
      r.group = G.name;
      r.label = it.label;
      r.solver = G.solver;
      r.term = G.term;
      r.kind = G.kind;
      r.knob = G.knob.empty() ? "variant" : G.knob;
      r.scene = scene;
      r.value = it.value;
      r.sets = base;
      r.sets.insert(r.sets.end(), it.sets.begin(), it.sets.end());
      try {
        if (it.value) {
          double v = *it.value;
          if (G.unit == "cell/c0") {  // the step in units of the run's cell / c0
            const auto s0 = impact::scene::load(scene, r.sets);
            v *= s0.foam.cell / s0.fluid.c0;
          }
          r.sets.push_back(G.knob + "=" + number(v, 10));
        }
        const auto s1 = impact::scene::load(scene, r.sets);
        for (auto& x : term_sets(G.term, s1)) r.sets.push_back(x);
        const auto s = impact::scene::load(scene, r.sets);
        r.resolution = G.solver == "sph" ? s.sph.d0 : s.foam.cell;
        r.end_time = s.run.end_time;
        r.cells_over_h0 = s.geometry.h0 / s.foam.cell;
        r.est_s = estimate(r, s);
      } catch (const std::exception& e) {
        r.refused = e.what();
      }
      std::string key = r.solver + "\n" + scene_text;
      for (const auto& x : r.sets) key += "\n" + x;
      r.stamp = hex(std::hash<std::string>{}(key));
      r.dir = out / "runs" / slug(G.name) / slug(it.label);
      G.runs.push_back(p.runs.size());
      p.runs.push_back(std::move(r));
    }
    p.groups.push_back(std::move(G));
  }
  return p;
}

// ------------------------------------------------------------------ runs

/// Runs argv with stdout and stderr into files; kills its process group
/// after limit_s. Returns the exit status (-1 when killed or interrupted).
int spawn(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err, double limit_s,
          bool& killed) {
  killed = false;
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    setpgid(0, 0);
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0) _exit(127);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execvp(a[0], a.data());
    std::fprintf(stderr, "study: cannot run %s\n", a[0]);
    _exit(127);
  }
  setpgid(pid, pid);
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el > limit_s || g_interrupted) {
      killed = !g_interrupted;
      kill(-pid, SIGTERM);
      for (int k = 0; k < 50 && waitpid(pid, &status, WNOHANG) != pid; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The first line of a file holding `needle`, else its last non-empty line.
std::string find_line(const fs::path& file, const std::string& needle) {
  std::ifstream f(file);
  std::string line, last;
  while (std::getline(f, line)) {
    if (!needle.empty() && line.find(needle) != std::string::npos) return line;
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

struct Tools {
  fs::path sph, foam_allrun;
  int np = 1;
};

Outcome read_outcome(const Run& r) {
  Outcome o;
  if (read_text(r.dir / "stamp") != r.stamp + "\n") return o;
  std::ifstream f(r.dir / "outcome.txt");
  std::string state;
  if (!std::getline(f, state) || state.empty()) return o;
  double ct = 0.;
  std::string detail;
  f >> ct;
  f.ignore(1);
  std::getline(f, detail);
  o.state = state;
  o.ct_s = ct;
  o.detail = detail;
  return o;
}

Outcome execute(const Run& r, const Tools& tools) {
  fs::remove_all(r.dir);
  fs::create_directories(r.dir);
  std::vector<std::string> argv;
  if (r.solver == "sph") {
    argv = {tools.sph.string(), "run", r.scene.string(), "--out", r.dir.string(), "--name", "run"};
  } else {
    argv = {tools.foam_allrun.string(), r.scene.string(), "--out", (r.dir / "case").string(), "--np",
            std::to_string(tools.np)};
  }
  for (const auto& s : r.sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  {
    std::ofstream cmd(r.dir / "command.txt");
    for (const auto& a : argv) cmd << a << " ";
    cmd << "\n";
  }
  const double limit = 5. * r.est_s + 120.;
  const auto t0 = std::chrono::steady_clock::now();
  bool killed = false;
  const int rc = spawn(argv, r.dir / "stdout.txt", r.dir / "stderr.txt", limit, killed);
  Outcome o;
  o.ct_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (g_interrupted) return o;  // no outcome written: the run is made again next time
  if (killed) {
    o.state = "hung";
    o.detail = "neither finished nor stopped on a check within " + fmt("%.0f", limit) + " s: killed";
  } else if (rc == impact::kExitOk) {
    o.state = "ok";
    o.detail = r.solver == "sph" ? find_line(r.dir / "stdout.txt", "CT ") : find_line(r.dir / "case" / "COMPLETE", "CT");
  } else if (rc == impact::kExitBadScene || rc == impact::kExitUsage) {
    o.state = "refused";
    o.detail = find_line(r.dir / "stderr.txt", "");
  } else if (r.solver == "foam" && fs::exists(r.dir / "case" / "log.foam-settings") &&
             find_line(r.dir / "stderr.txt", "foam-settings failed").find("foam-settings failed") != std::string::npos) {
    o.state = "refused";  // the case generator refused the scene (e.g. h0 not a whole number of cells)
    o.detail = find_line(r.dir / "case" / "log.foam-settings", "");
  } else {
    o.state = "failed";
    if (r.solver == "sph") {
      o.detail = find_line(r.dir / "stderr.txt", "failed:");
      if (const auto at = o.detail.rfind("failed: "); at != std::string::npos) o.detail = o.detail.substr(at + 8);
    } else {
      const fs::path checks = r.dir / "case" / "log.checks";
      o.detail = fs::exists(checks) ? find_line(checks, "") : find_line(r.dir / "stderr.txt", "");
    }
    if (o.detail.empty()) o.detail = "exit " + std::to_string(rc) + ", no message";
  }
  std::ofstream f(r.dir / "outcome.txt");
  f << o.state << "\n" << o.ct_s << " " << o.detail << "\n";
  std::ofstream(r.dir / "stamp") << r.stamp << "\n";
  return o;
}

// ------------------------------------------------------------------ metrics

std::vector<Metric> measure(const Run& r) {
  using namespace impact;
  scene::Scene s = scene::load(r.scene, r.sets);
  std::optional<compare::Record> rs, rf;
  if (r.solver == "sph") rs = compare::read_sph(r.dir / "run.h5");
  else rf = compare::read_foam(r.dir / "case");
  const compare::Inputs in = compare::make_inputs(std::move(s), r.scene.string(), std::move(rs), std::move(rf));
  const compare::Tables t = compare::make_tables(in);
  const compare::Record& rec = in.sph ? *in.sph : *in.foam;
  std::vector<Metric> m;
  if (in.scene.physics.compressible) {
    const auto st = compare::very_short_times(in.scene);
    for (const auto& row : t.very_short)
      if (row.solver == r.solver && !st.empty() && row.st == st.front()) {
        m.push_back({"peak", row.peak_pa, row.pj_pa, row.rel_err, "p_J = rho0 c0 v0"});
        break;
      }
    for (const auto& w : t.wall_agreement)
      if (w.pair == r.solver + "-acoustic" && (w.window == "plateau" || w.window == "relief"))
        m.push_back({"bed_" + w.window, w.rms_rel, 0., w.rms_rel, "acoustic series (RMS over p_J)"});
    if (r.term == "short") {
      for (const auto& i : t.impulse)
        if (std::abs(i.window_s - 0.01) < 1e-12 && i.y == in.scene.probes.heights.front()) {
          const auto v = r.solver == "sph" ? i.sph : i.foam;
          if (v) m.push_back({"impulse_bed", *v, i.cooker_peregrine, *v / i.cooker_peregrine - 1., "P(y) at the bed"});
        } else if (std::isnan(i.y)) {  // the whole wall: force impulse against the depth integral of P
          const auto v = r.solver == "sph" ? i.sph : i.foam;
          if (v) m.push_back({"impulse_wall", *v, i.cooker_peregrine, *v / i.cooker_peregrine - 1., "integral of P(y) over h0"});
        }
      // Run-up at the end: no analytic reference; against the group's reference run (later)
      for (std::size_t k = rec.runup.size(); k-- > 0;)
        if (std::isfinite(rec.runup[k])) {
          m.push_back({"runup", rec.runup[k], 0., 0., ""});
          break;
        }
    }
  } else {
    for (const auto& row : t.long_term) {
      if (row.solver != r.solver) continue;
      // The jet's largest run-up: no analytic reference (a thin sheet leaves the
      // wall's top corner at a speed the resolution sets); against the group's reference run
      if (row.regime == "jet") {
        if (row.runup_m) m.push_back({"jet_runup", *row.runup_m, 0., 0., ""});
        continue;  // the jump relation describes the jet's flow only once it has settled
      }
      if (row.regime != "reflected bore") continue;  // a tank's water column: no theory here
      if (row.h1_m) m.push_back({"bore_h1", *row.h1_m, row.h1_theory_m, *row.h1_m / row.h1_theory_m - 1., "jump relation h1"});
      if (row.bore_speed_mps)
        m.push_back({"bore_speed", *row.bore_speed_mps, row.bore_speed_theory_mps,
                     *row.bore_speed_mps / row.bore_speed_theory_mps - 1., "jump relation w"});
      if (row.wall_force_npm)
        m.push_back({"wall_force", *row.wall_force_npm, row.ref_force_npm, *row.wall_force_npm / row.ref_force_npm - 1.,
                     "rho0 g h1^2 / 2"});
    }
  }
  return m;
}

// ------------------------------------------------------------------ tables

struct Measured {
  Outcome outcome;
  std::vector<Metric> metrics;
  std::string measure_error;  ///< a run that finished but could not be read
};

/// Fills the metrics with no analytic reference (run-up) from each group's
/// reference run: the finest of a resolution series, the first run otherwise.
void relative_metrics(const Plan& p, std::vector<Measured>& M) {
  for (const auto& G : p.groups) {
    std::optional<std::size_t> ref;
    for (std::size_t k : G.runs) {
      if (M[k].outcome.state != "ok") continue;
      if (!ref) ref = k;
      else if (G.convergence && p.runs[k].resolution < p.runs[*ref].resolution) ref = k;
    }
    for (std::size_t k : G.runs)
      for (auto& m : M[k].metrics) {
        if (!m.against.empty()) continue;
        if (ref && k == *ref) {  // the reference itself: no error, and not a point of the trade
          m.reference = m.value;
          m.error = NAN;
          m.against = "none (the group's reference run for this metric)";
          continue;
        }
        const Metric* r = nullptr;
        if (ref)
          for (const auto& x : M[*ref].metrics)
            if (x.name == m.name) r = &x;
        if (!r || r->value == 0.) {
          m.against = "none";
          m.error = NAN;
          continue;
        }
        m.reference = r->value;
        m.error = m.value / r->value - 1.;
        m.against = "run " + p.runs[*ref].label + " (no analytic reference)";
      }
  }
}

std::string status_of(const Measured& m) {
  const auto& o = m.outcome;
  if (!m.measure_error.empty()) return "unreadable: " + m.measure_error;
  if (o.state == "ok") return "ok";
  return o.detail.empty() ? o.state : o.state + ": " + o.detail;
}

std::string value_text(const Run& r) { return r.value ? number(*r.value, 6) : r.label; }

std::string trade_csv(const Plan& p, const std::vector<Measured>& M) {
  std::ostringstream o;
  o << "solver,scene,knob,value,ct_s,metric,error,status\n";
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const Run& r = p.runs[k];
    if (r.kind != "trade") continue;
    const std::string head = r.solver + "," + csv_quote(r.scene.stem().string() + " (" + r.term + ")") + "," +
                             csv_quote(r.knob) + "," + csv_quote(value_text(r)) + ",";
    const std::string ct = M[k].outcome.state == "ok" || M[k].outcome.state == "failed" ? number(M[k].outcome.ct_s, 4) : "";
    if (M[k].metrics.empty()) {
      o << head << ct << ",,," << csv_quote(status_of(M[k])) << "\n";
      continue;
    }
    for (const auto& m : M[k].metrics)
      o << head << ct << "," << m.name << "," << (std::isfinite(m.error) ? number(m.error, 5) : "") << ","
        << csv_quote("ok; against " + m.against) << "\n";
  }
  return o.str();
}

/// The trade's points of one metric and solver: (CT, |error|, run).
struct Point {
  double ct, err;
  std::size_t run;
};

std::vector<Point> points(const Plan& p, const std::vector<Measured>& M, const std::string& solver,
                          const std::string& metric) {
  std::vector<Point> v;
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    if (p.runs[k].kind != "trade" || p.runs[k].solver != solver || M[k].outcome.state != "ok") continue;
    for (const auto& m : M[k].metrics)
      if (m.name == metric && std::isfinite(m.error)) v.push_back({M[k].outcome.ct_s, std::abs(m.error), k});
  }
  std::sort(v.begin(), v.end(), [](const Point& a, const Point& b) { return a.ct < b.ct; });
  return v;
}

/// The non-dominated points (no other is both cheaper and more accurate), by CT.
std::vector<Point> front(const std::vector<Point>& v) {
  std::vector<Point> f;
  double best = INFINITY;
  for (const auto& x : v)
    if (x.err < best) {
      f.push_back(x);
      best = x.err;
    }
  return f;
}

const std::vector<std::string> kMetrics{"peak",    "bed_plateau", "bed_relief", "impulse_bed", "impulse_wall",
                                        "runup",   "jet_runup",   "bore_h1",    "bore_speed", "wall_force"};

struct Fit {
  double order = NAN, r2 = NAN, richardson = NAN;
  int n = 0;
};

Fit fit_order(const std::vector<std::pair<double, double>>& he,  // (h, |error|), h ascending
              const std::vector<std::pair<double, double>>& hv) {  // (h, value)
  Fit f;
  f.n = static_cast<int>(he.size());
  if (he.size() >= 3) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    const double n = static_cast<double>(he.size());
    for (const auto& [h, e] : he) {
      const double x = std::log(h), y = std::log(std::max(e, 1e-12));
      sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
    }
    const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    f.order = cov / vx;
    f.r2 = vy > 0. ? cov * cov / (vx * vy) : 1.;
  }
  if (hv.size() >= 3) {  // from the three finest: (f3 - f2) / (f2 - f1) = r^p
    const auto& [h1, f1] = hv[0];
    const auto& [h2, f2] = hv[1];
    const auto& [h3, f3] = hv[2];
    const double r = h2 / h1;
    if (std::abs(h3 / h2 - r) < 1e-6 * r && f2 != f1) f.richardson = std::log(std::abs((f3 - f2) / (f2 - f1))) / std::log(r);
  }
  return f;
}

std::string convergence_csv(const Plan& p, const std::vector<Measured>& M, std::ostringstream& md) {
  std::ostringstream o;
  o << "solver,metric,order,r2,group,knob,resolutions,richardson_order\n";
  md << "| solver | group | metric | order | r2 | Richardson order (three finest) | resolutions |\n|---|---|---|---|---|---|---|\n";
  for (const auto& G : p.groups) {
    if (!G.convergence) continue;
    for (const auto& name : kMetrics) {
      std::vector<std::pair<double, double>> he, hv;
      std::string res;
      for (std::size_t k : G.runs) {
        if (M[k].outcome.state != "ok") continue;
        for (const auto& m : M[k].metrics)
          if (m.name == name) {
            if (std::isfinite(m.error) && m.against.find("no analytic") == std::string::npos)
              he.push_back({p.runs[k].resolution, std::abs(m.error)});
            hv.push_back({p.runs[k].resolution, m.value});
            if (!res.empty()) res += ' ';
            res += number(p.runs[k].resolution, 4);
          }
      }
      if (hv.size() < 3) continue;
      std::sort(he.begin(), he.end());
      std::sort(hv.begin(), hv.end());
      const Fit f = fit_order(he, hv);
      auto n = [](double x) { return std::isfinite(x) ? number(x, 3) : std::string{}; };
      o << G.solver << "," << name << "," << n(f.order) << "," << n(f.r2) << "," << G.name << "," << G.knob << ","
        << csv_quote(res) << "," << n(f.richardson) << "\n";
      md << "| " << G.solver << " | " << G.name << " | " << name << " | " << (n(f.order).empty() ? "-" : n(f.order))
         << " | " << (n(f.r2).empty() ? "-" : n(f.r2)) << " | " << (n(f.richardson).empty() ? "-" : n(f.richardson))
         << " | " << res << " |\n";
    }
  }
  return o.str();
}

std::string cost_csv(const Plan& p, const std::vector<Measured>& M, std::ostringstream& md) {
  std::ostringstream o;
  o << "solver,switched,ct_s,ct_saved_s,ct_saved_pct,metric,error,baseline_error,status\n";
  md << "| solver | switched | CT [s] | CT saved | metric changes (error, baseline's in brackets) | status |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& G : p.groups) {
    if (G.kind != "cost" || G.runs.empty()) continue;
    const std::size_t b = G.runs.front();
    for (std::size_t k : G.runs) {
      const Run& r = p.runs[k];
      const bool ok = M[k].outcome.state == "ok", base_ok = M[b].outcome.state == "ok";
      const double ct = M[k].outcome.ct_s, ctb = M[b].outcome.ct_s;
      const bool both = ok && base_ok;
      const double pct = 100. * (ctb - ct) / ctb;
      const std::string saved = both ? number(ctb - ct, 4) : "", pct_text = both ? number(pct, 3) : "";
      std::string changes;
      if (M[k].metrics.empty())
        o << r.solver << "," << csv_quote(r.label) << "," << (ok ? number(ct, 4) : "") << "," << saved << ","
          << pct_text << ",,,," << csv_quote(status_of(M[k])) << "\n";
      for (const auto& m : M[k].metrics) {
        std::optional<double> be;  // the baseline's error of the same metric
        for (const auto& x : M[b].metrics)
          if (x.name == m.name && std::isfinite(x.error)) be = x.error;
        o << r.solver << "," << csv_quote(r.label) << "," << number(ct, 4) << "," << saved << "," << pct_text << ","
          << m.name << "," << (std::isfinite(m.error) ? number(m.error, 4) : "") << "," << (be ? number(*be, 4) : "")
          << ",ok\n";
        changes += m.name + " " + (std::isfinite(m.error) ? fmt("%+.2f %%", 100. * m.error) : "-") +
                   (be ? " (" + fmt("%+.2f %%", 100. * *be) + ")" : "") + "; ";
      }
      md << "| " << r.solver << " | " << r.label << " | " << (ok ? fmt("%.1f", ct) : "-") << " | "
         << (both ? fmt("%.0f %%", pct) : "-") << " | " << changes << " | " << status_of(M[k])
         << " |\n";
    }
  }
  return o.str();
}

std::string outcome_word(const Measured& m) {
  const auto& s = m.outcome.state;
  return s == "ok" ? "stable" : s;
}

std::string stability_csv(const Plan& p, const std::vector<Measured>& M) {
  std::ostringstream o;
  o << "solver,knob,value,outcome,detail\n";
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const Run& r = p.runs[k];
    if (r.kind != "stability") continue;
    std::string detail = M[k].outcome.detail;
    if (M[k].outcome.state == "ok") {  // "CT    3.12 s (...)" as one spaced line
      std::string t;
      for (char c : detail)
        if (c != ' ' || (!t.empty() && t.back() != ' ')) t += c;
      detail = t;
    }
    if (M[k].outcome.state == "ok") detail = "ran to ST " + impact::number(r.end_time, 4) +
                                             " s; " + detail;
    o << r.solver << "," << csv_quote(r.group + ": " + r.knob) << "," << csv_quote(value_text(r)) << ","
      << outcome_word(M[k]) << "," << csv_quote(detail) << "\n";
  }
  return o.str();
}

// ------------------------------------------------------------------ figures

void figures(const Plan& p, const std::vector<Measured>& M, const fs::path& out) {
  const fs::path data = out / "data";
  fs::create_directories(data);
  std::vector<std::string> panels;
  for (const auto& name : kMetrics) {
    bool any = false;
    for (const char* solver : {"sph", "foam"}) {
      const auto v = points(p, M, solver, name);
      if (v.empty()) continue;
      any = true;
      std::ostringstream a, f;
      for (const auto& x : v) a << x.ct << " " << std::max(x.err, 1e-5) << "\n";
      for (const auto& x : front(v)) f << x.ct << " " << std::max(x.err, 1e-5) << "\n";
      impact::compare::write_file(data / ("pareto_" + name + "_" + solver + ".dat"), a.str());
      impact::compare::write_file(data / ("front_" + name + "_" + solver + ".dat"), f.str());
    }
    if (any) panels.push_back(name);
  }
  std::ostringstream g;
  const int cols = 3, rows = std::max<int>(1, (static_cast<int>(panels.size()) + cols - 1) / cols);
  g << "set terminal pngcairo size " << 480 * cols << "," << 400 * rows << " font ',10'\nset output 'pareto.png'\n"
    << "set multiplot layout " << rows << "," << cols << " title 'Error against computing time (2 cores); lines: the non-dominated settings'\n"
    << "set logscale xy\nset xlabel 'CT [s]'\nset ylabel '|error|'\nset grid\nset key top right\n"
    << "set format y '%g'\nset termoption noenhanced\n";
  for (const auto& name : panels) {
    g << "set title '" << name << "'\nplot ";
    bool first = true;
    for (const char* solver : {"sph", "foam"}) {
      if (!fs::exists(data / ("pareto_" + name + "_" + solver + ".dat"))) continue;
      const char* c = impact::compare::solver_colour(solver);
      g << (first ? "" : ", ") << "'data/pareto_" << name << "_" << solver << ".dat' w p pt 7 ps 1 lc rgb '" << c
        << "' t '" << (std::string(solver) == "sph" ? "SPH" : "OpenFOAM") << "', 'data/front_" << name << "_" << solver
        << ".dat' w l lw 2 lc rgb '" << c << "' notitle";
      first = false;
    }
    g << "\n";
  }
  g << "unset multiplot\n";
  impact::compare::write_file(out / "pareto.gp", g.str());
  if (!panels.empty()) impact::compare::run_gnuplot(out / "pareto.gp");

  // The stability map: one row per group, one column per value, coloured by outcome.
  std::ostringstream d, s;
  int row = 0, columns = 1;
  std::string ytics;
  for (const auto& G : p.groups) {
    if (G.kind != "stability" || G.runs.empty()) continue;
    int col = 0;
    for (std::size_t k : G.runs) {
      const auto w = outcome_word(M[k]);
      const int code = w == "stable" ? 0 : w == "failed" ? 1 : w == "refused" ? 2 : w == "hung" ? 3 : 4;
      d << col << " " << row << " " << code << " \"" << value_text(p.runs[k]) << "\"\n";
      ++col;
    }
    columns = std::max(columns, col);
    ytics += (ytics.empty() ? "" : ", ") + std::string("'") + G.name + "' " + std::to_string(row);
    ++row;
  }
  impact::compare::write_file(data / "stability.dat", d.str());
  s << "set terminal pngcairo size 1200," << 120 + 70 * row << " font ',10'\nset output 'stability.png'\n"
    << "set title 'Stability map: each run of a sweep, in the order run'\n"
    << "set ytics (" << ytics << ")\nset yrange [-0.7:" << row - 0.3 << "]\nset xrange [-0.7:" << columns - 0.3 << "]\nunset xtics\n"
    << "set palette defined (0 '#2ca02c', 1 '#d62728', 2 '#ff7f0e', 3 '#9467bd', 4 '#bbbbbb')\nset cbrange [0:4]\n"
    << "unset colorbox\nset key outside bottom horizontal\nset lmargin 22\nset termoption noenhanced\n"
    << "plot 'data/stability.dat' u 1:2:3 w p pt 5 ps 5 lc palette notitle, '' u 1:2:4 w labels offset 0,-1.6 "
       "font ',8' notitle";
  const char* legend[] = {"ran to its end", "stopped by a check", "refused by the scene", "hung (a bug)",
                          "not run (budget, or the sweep failed before)"};
  for (int c = 0; c < 5; ++c)
    s << ", NaN w p pt 5 ps 2 lc palette cb " << c << " t '" << legend[c] << "'";
  s << "\n";
  impact::compare::write_file(out / "stability.gp", s.str());
  if (row > 0) impact::compare::run_gnuplot(out / "stability.gp");
}

// ------------------------------------------------------------------ study.md

std::string pct(double e) { return fmt("%.2f %%", 100. * e); }

void study_md(const Plan& p, const std::vector<Measured>& M, std::ostringstream& conv, std::ostringstream& cost,
              const fs::path& out, double planned_s, double spent_s) {
  std::ostringstream o;
  o << "# The speed/accuracy study\n\n";
  int counts[6] = {0, 0, 0, 0, 0, 0};
  for (const auto& m : M) {
    const auto& s = m.outcome.state;
    ++counts[s == "ok" ? 0 : s == "failed" ? 1 : s == "refused" ? 2 : s == "hung" ? 3 : s == "skipped" ? 4 : 5];
  }
  o << p.runs.size() << " runs planned, CT estimate " << fmt("%.0f", planned_s) << " s against a budget of "
    << fmt("%.0f", p.budget_s) << " s; CT spent in this call " << fmt("%.0f", spent_s) << " s (runs kept from "
    << "an earlier call cost nothing). Outcomes: " << counts[0] << " ok, " << counts[1] << " failed on a check, "
    << counts[2] << " refused by the scene, " << counts[3] << " hung, " << counts[4] << " skipped (over budget), "
    << counts[5] << " not run. CT is the wall-clock time of each solver command on 2 cores (SPH 2 threads, "
    << "OpenFOAM 2 ranks, its mesh and set-up included).\n\n";
  o << "Errors: `peak` = field peak at 0.84 h0/c0 / p_J - 1; `bed_plateau`, `bed_relief` = RMS of the bed probe "
       "minus the acoustic series over 0.1-0.9 and 1.05-1.4 h0/c0 (each run's own c0), over p_J; `impulse_bed` = "
       "bed-probe impulse over 0-0.01 s / P(y) - 1 (P, Cooker-Peregrine, is the incompressible limit: over 0.01 "
       "s the acoustic impulse itself is above it); `impulse_wall` = the wall force's impulse over 0-0.01 s "
       "(still water's hydrostatic part removed) / the integral of P over the depth - 1; `runup` = run-up at 0.01 s against the group's finest run (no "
       "analytic reference); `jet_runup` = the largest run-up of the Fr = 2.86 jet against the group's finest run "
       "(no analytic reference: the sheet leaves the wall's top corner at a speed the resolution sets); "
       "`bore_h1`, `bore_speed`, `wall_force` = the Fr = 0.1 reflected bore against the "
       "jump relation and rho0 g h1^2 / 2.\n\n";

  o << "## Cheapest setting per accuracy level\n\n| metric | solver | within 1 % | within 3 % | within 10 % | "
       "best measured |\n|---|---|---|---|---|---|\n";
  for (const auto& name : kMetrics)
    for (const char* solver : {"sph", "foam"}) {
      const auto v = points(p, M, solver, name);
      if (v.empty()) continue;
      o << "| " << name << " | " << solver << " |";
      for (double lim : {0.01, 0.03, 0.10}) {
        const auto it = std::find_if(v.begin(), v.end(), [&](const Point& x) { return x.err <= lim; });
        if (it == v.end()) o << " none |";
        else o << " " << p.runs[it->run].group << ": " << p.runs[it->run].label << " (" << fmt("%.1f", it->ct) << " s, "
               << pct(it->err) << ") |";
      }
      const auto best = std::min_element(v.begin(), v.end(), [](const Point& a, const Point& b) { return a.err < b.err; });
      o << " " << p.runs[best->run].group << ": " << p.runs[best->run].label << " (" << fmt("%.1f", best->ct) << " s, "
        << pct(best->err) << ") |\n";
    }

  o << "\n## Convergence (convergence.csv)\n\nOrder: slope of log |error| against log d0 (cell) over the "
       "series; Richardson: from the metric's values at the three finest resolutions.\n\n"
    << conv.str();
  o << "\n## The cost of each term (cost.csv)\n\n" << cost.str();

  o << "\n## Stability (stability.csv, stability.png)\n\n";
  for (const auto& G : p.groups) {
    if (G.kind != "stability" || G.runs.empty()) continue;
    o << "- " << G.solver << " " << G.name << ":";
    for (std::size_t k : G.runs) {
      o << " " << value_text(p.runs[k]) << " " << outcome_word(M[k]);
      if (M[k].outcome.state == "failed" || M[k].outcome.state == "hung") o << " (" << M[k].outcome.detail << ")";
      o << ";";
    }
    o << "\n";
  }

  o << "\n## The OpenFOAM bed probe (scenes with at least 30 cells over h0)\n\nTarget: plateau within 2 %, relief "
       "within 3 % RMS.\n\n| run | cells over h0 | CT [s] | plateau | relief | meets |\n|---|---|---|---|---|---|\n";
  std::optional<std::size_t> cheapest;
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const Run& r = p.runs[k];
    if (r.solver != "foam" || r.kind != "trade" || M[k].outcome.state != "ok") continue;
    std::optional<double> pl, re;
    for (const auto& m : M[k].metrics) {
      if (m.name == "bed_plateau") pl = m.error;
      if (m.name == "bed_relief") re = m.error;
    }
    if (!pl || !re) continue;
    const double n = r.cells_over_h0;
    if (n < 29.5) continue;
    const bool meets = *pl <= 0.02 && *re <= 0.03;
    if (meets && (!cheapest || M[k].outcome.ct_s < M[*cheapest].outcome.ct_s)) cheapest = k;
    o << "| " << r.group << ": " << r.label << " | " << fmt("%.0f", n) << " | " << fmt("%.1f", M[k].outcome.ct_s)
      << " | " << pct(*pl) << " | " << pct(*re) << " | " << (meets ? "yes" : "no") << " |\n";
  }
  o << "\n" << (cheapest ? "Cheapest that meets it: " + p.runs[*cheapest].group + ": " + p.runs[*cheapest].label + " (" +
                               fmt("%.1f", M[*cheapest].outcome.ct_s) + " s)."
                         : std::string("No run meets it."))
    << "\n";
  impact::compare::write_file(out / "study.md", o.str());
}

void on_signal(int) { g_interrupted = true; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The speed/accuracy study of both solvers (see bench/study.toml)"};
  std::string plan_file, out_dir;
  bool quick = false;
  std::optional<double> budget;
  Tools tools;
  app.add_option("--plan", plan_file, "The study plan (TOML)")->required();
  app.add_option("--out", out_dir, "Results folder (runs/ and the tables)")->required();
  app.add_flag("--quick", quick, "The plan's reduced grid and budget");
  bool dry_run = false;
  app.add_flag("--dry-run", dry_run, "State the plan and its budget, run nothing");
  app.add_option("--budget", budget, "CT budget [s], instead of the plan's")->check(CLI::PositiveNumber);
  app.add_option("--np", tools.np, "MPI ranks of the OpenFOAM runs")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? impact::kExitOk : impact::kExitUsage;
  }
  const fs::path build = std::getenv("IMPACT_BUILD_DIR") ? fs::path(std::getenv("IMPACT_BUILD_DIR")) : fs::path(IMPACT_BUILD_DIR);
  tools.sph = fs::absolute(build / "sph" / "sph");
  tools.foam_allrun = fs::path(IMPACT_SOURCE_DIR) / "foam_case" / "Allrun";
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    const fs::path out = fs::absolute(out_dir);
    fs::create_directories(out);
    Plan p = read_plan(plan_file, out, quick, budget);
    std::vector<Measured> M(p.runs.size());

    // The budget, up front.
    double planned = 0.;
    std::printf("study: %zu runs (%s); CT estimate per run from particle/cell count x steps\n", p.runs.size(),
                quick ? "quick" : "full");
    std::printf("%-22s %-28s %-6s %10s  %s\n", "group", "run", "solver", "estimate", "plan");
    for (std::size_t k = 0; k < p.runs.size(); ++k) {
      const Run& r = p.runs[k];
      std::string plan;
      if (!r.refused.empty()) {
        M[k].outcome = {"refused", 0., r.refused};
        plan = "refused by the scene";
      } else if (const Outcome o = read_outcome(r); o.state != "not run") {
        M[k].outcome = o;
        plan = "kept (" + o.state + ")";
      } else if (planned + r.est_s > p.budget_s) {
        M[k].outcome = {"skipped", 0., "estimate " + fmt("%.0f", r.est_s) + " s beyond the budget of " +
                                           fmt("%.0f", p.budget_s) + " s"};
        plan = "skipped (over budget)";
      } else {
        planned += r.est_s;
        plan = "run";
      }
      std::printf("%-22s %-28s %-6s %8.0f s  %s\n", r.group.c_str(), r.label.c_str(), r.solver.c_str(), r.est_s,
                  plan.c_str());
    }
    std::printf("study: budget %.0f s; runs to make: estimate %.0f s\n", p.budget_s, planned);
    std::fflush(stdout);
    if (dry_run) return impact::kExitOk;

    // The runs, in plan order; a sweep stops at its first failure when asked.
    const auto t0 = std::chrono::steady_clock::now();
    double done_est = 0.;
    int made = 0;
    for (const auto& G : p.groups) {
      bool failed_before = false;
      for (std::size_t k : G.runs) {
        const Run& r = p.runs[k];
        if (failed_before && M[k].outcome.state != "refused") {
          M[k].outcome = {"not run", 0., "the sweep failed at an earlier value"};
          continue;
        }
        if (M[k].outcome.state == "not run") {
          const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double eta = done_est > 0. ? (planned - done_est) * el / done_est : planned - done_est;
          std::printf("study: [%.0f s, ETA %.0f s] %s %s (%s, estimate %.0f s) ...", el, eta, r.group.c_str(),
                      r.label.c_str(), r.solver.c_str(), r.est_s);
          std::fflush(stdout);
          M[k].outcome = execute(r, tools);
          if (g_interrupted) {
            std::printf(" interrupted\nstudy: interrupted; the runs done are kept for the next call\n");
            return impact::kExitFailed;
          }
          done_est += r.est_s;
          ++made;
          std::printf(" %s in %.1f s%s\n", M[k].outcome.state.c_str(), M[k].outcome.ct_s,
                      M[k].outcome.state == "ok" ? "" : (": " + M[k].outcome.detail).c_str());
          std::fflush(stdout);
        }
        const auto& st = M[k].outcome.state;
        if (G.until_failure && (st == "failed" || st == "hung" || st == "refused")) failed_before = true;
      }
    }
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // Metrics of every finished run.
    for (std::size_t k = 0; k < p.runs.size(); ++k) {
      if (M[k].outcome.state != "ok" || p.runs[k].kind == "stability") continue;
      try {
        M[k].metrics = measure(p.runs[k]);
      } catch (const std::exception& e) {
        M[k].measure_error = e.what();
      }
    }
    relative_metrics(p, M);

    std::ostringstream conv_md, cost_md;
    impact::compare::write_file(out / "trade.csv", trade_csv(p, M));
    impact::compare::write_file(out / "convergence.csv", convergence_csv(p, M, conv_md));
    impact::compare::write_file(out / "cost.csv", cost_csv(p, M, cost_md));
    impact::compare::write_file(out / "stability.csv", stability_csv(p, M));
    {
      std::ostringstream o;
      o << "group,run,solver,kind,estimate_s,ct_s,state,detail,dir\n";
      for (std::size_t k = 0; k < p.runs.size(); ++k) {
        const Run& r = p.runs[k];
        o << csv_quote(r.group) << "," << csv_quote(r.label) << "," << r.solver << "," << r.kind << ","
          << number(r.est_s, 4) << "," << number(M[k].outcome.ct_s, 4) << "," << M[k].outcome.state << ","
          << csv_quote(M[k].outcome.detail) << "," << csv_quote(fs::relative(r.dir, out).string()) << "\n";
      }
      impact::compare::write_file(out / "runs.csv", o.str());
    }
    figures(p, M, out);
    study_md(p, M, conv_md, cost_md, out, planned, spent);
    int hung = 0, unreadable = 0;
    for (const auto& m : M) {
      hung += m.outcome.state == "hung";
      unreadable += !m.measure_error.empty();
    }
    std::printf("study: %d runs made in %.0f s; %s/study.md, trade.csv, pareto.png, convergence.csv, cost.csv, "
                "stability.csv, stability.png written\n", made, spent, out.c_str());
    if (hung || unreadable) {
      std::fprintf(stderr, "study: %d run(s) hung and %d finished run(s) could not be read (see runs.csv)\n", hung,
                   unreadable);
      return impact::kExitFailed;
    }
    return impact::kExitOk;
  } catch (const PlanError& e) {
    std::fprintf(stderr, "study: %s\n", e.what());
    return impact::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study: %s\n", e.what());
    return impact::kExitFailed;
  }
}

/// \file study.hpp
/// \brief The speed/accuracy study's parts: the plan and its runs
///        (plan.cpp), running them (execute.cpp), measuring them
///        (measure.cpp: metrics and the tables), the figures and study.md
///        (figures.cpp), the command (main.cpp).
#pragma once

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>


#include <CLI/CLI.hpp>
#include <toml++/toml.h>

#include "impact/compare/figures.hpp"
#include "impact/compare/foam_reader.hpp"
#include "impact/compare/record.hpp"
#include "impact/compare/tables.hpp"
#include "impact/plan/pool.hpp"
#include "impact/plan/run.hpp"
#include "impact/plan/runner.hpp"
#include "impact/scene/exit_codes.hpp"
#include "impact/scene/format.hpp"
#include "impact/scene/scene.hpp"


namespace impact::study {

namespace fs = std::filesystem;
using impact::number;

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
  /// An earlier run of the plan with the same stamp: the run is made once,
  /// in that run's folder, and serves both.
  std::optional<std::size_t> same_as;
};

/// The run as the run plan knows it: its folder holds the stamp, the SPH
/// run file run.h5 or the OpenFOAM case case/.
/// An SPH run takes `threads` threads (0: the scene's); they are not part of
/// the stamp (the results do not depend on them).
inline impact::plan::RunSpec spec(const Run& r, int threads = 0) {
  const bool sph = r.solver == "sph";
  return {sph ? impact::plan::Solver::sph : impact::plan::Solver::foam, r.scene, r.sets, r.dir,
          sph ? r.dir / "run.h5" : r.dir / "case", threads};
}

using Tools = impact::plan::Tools;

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


/// A plan that cannot be read or makes no sense (exit 4, bad input).
struct PlanError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Measured {
  Outcome outcome;
  std::vector<Metric> metrics;
  std::string measure_error;  ///< a run that finished but could not be read
};

/// The metrics the trade tables, in their order.
inline const std::vector<std::string> kMetrics{"peak",    "bed_plateau", "bed_relief", "impulse_bed", "impulse_wall",
                                               "runup",   "jet_runup",   "bore_h1",    "bore_speed", "wall_force"};

/// The trade's points of one metric and solver: (CT, |error|, run).
struct Point {
  double ct, err;
  std::size_t run;
};
std::vector<Point> points(const Plan& p, const std::vector<Measured>& M, const std::string& solver,
                          const std::string& metric);
/// The non-dominated points (no other is both cheaper and more accurate), by CT.
std::vector<Point> front(const std::vector<Point>& v);

std::string read_text(const fs::path& p);
/// v formatted by a {fmt} spec.
std::string str(fmt::format_string<double> f, double v);
std::string csv_quote(const std::string& s);

/// Reads the plan; every run's overrides, estimate, stamp and folder. Throws PlanError.
Plan read_plan(const fs::path& file, const fs::path& out, bool quick, std::optional<double> budget);

/// A run's recorded outcome when its stamp matches ("not run" otherwise).
Outcome read_outcome(const Run& r);
/// Makes the run (the solver's own command; an SPH run on `threads`
/// threads) and records its outcome.
Outcome execute(const Run& r, const Tools& tools, const impact::plan::Launcher& how, int threads);

/// A finished run's figures against their references.
std::vector<Metric> measure(const Run& r);
/// The metrics with no analytic reference, from each group's reference run.
void relative_metrics(const Plan& p, std::vector<Measured>& M);
std::string trade_csv(const Plan& p, const std::vector<Measured>& M);
std::string convergence_csv(const Plan& p, const std::vector<Measured>& M, std::ostringstream& md);
std::string cost_csv(const Plan& p, const std::vector<Measured>& M, std::ostringstream& md);
std::string stability_csv(const Plan& p, const std::vector<Measured>& M);
std::string outcome_word(const Measured& m);
std::string status_of(const Measured& m);
std::string value_text(const Run& r);

/// pareto.png, stability.png (gnuplot), with their data and scripts.
void figures(const Plan& p, const std::vector<Measured>& M, const fs::path& out);
/// study.md: the budget, the trade, the orders, the cost and the stability map.
void study_md(const Plan& p, const std::vector<Measured>& M, std::ostringstream& conv, std::ostringstream& cost,
              const fs::path& out, double planned_s, double spent_s,
              const std::string& sharing);

}  // namespace impact::study

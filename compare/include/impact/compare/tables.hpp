/// \file tables.hpp
/// \brief The suite's tables: one scene, its SPH and OpenFOAM runs and the
///        analytic references, reduced to rows, and written as CSV and Markdown.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "impact/compare/experiment.hpp"
#include "impact/compare/long_term.hpp"
#include "impact/compare/record.hpp"
#include "impact/scene/scene.hpp"

namespace impact::compare {

/// \brief What the tables are computed from. Either run may be absent; the
///        acoustic series is sampled on the runs' common time grid.
struct Inputs {
  scene::Scene scene;
  std::string scene_file;
  std::optional<Record> sph, foam;
  /// The same runs repeated with v0 x 1.01 (the short term's test of
  /// reproducibility); absent when not run.
  std::optional<Record> sph_repro, foam_repro;
  Record acoustic;  ///< solver "acoustic": the strip series at the probe heights
  /// The measurements the scene's [experiment] names (compare report --data);
  /// absent for a scene without one.
  std::optional<ExperimentData> experiment;

  /// The records present, SPH first, then OpenFOAM.
  [[nodiscard]] std::vector<const Record*> runs() const;
};

/// \brief Gather the inputs: computes the acoustic series at the probe
///        heights on the time grid of the SPH run (else the OpenFOAM run, else
///        the scene's probe interval), up to the run's end and 2 L / c0.
[[nodiscard]] Inputs make_inputs(scene::Scene scene, std::string scene_file,
                                 std::optional<Record> sph, std::optional<Record> foam);

/// Very-short-term field peak, Table 1 style.
struct VeryShortRow {
  std::string solver;  ///< sph, foam, paper-sph, paper-flow3d, analytic
  double c0 = 0., st = 0., peak_pa = 0., pj_pa = 0., rel_err = 0.;
  std::optional<double> ct_s;  ///< computing time from the run's start to st [s], when recorded
};

/// Bed-probe wall pressure of one series against another over a window.
struct AgreementRow {
  double c0 = 0.;
  std::string pair;    ///< "sph-acoustic", "foam-acoustic", "sph-foam"
  std::string window;  ///< "plateau", "relief", "all"
  double t0 = 0., t1 = 0.;
  double rms_rel = 0., peak_rel = 0.;  ///< of the difference, over p_J
  int samples = 0;
};

/// Wall pressure impulse at one probe height, or (y NaN) of the whole wall:
/// the force impulse per width [N s/m] against the integral of P(y) over the depth.
struct ImpulseRow {
  double y = 0., window_s = 0.;
  double cooker_peregrine = 0.;  ///< P(y), the incompressible limit [Pa s]
  double acoustic = 0.;          ///< the strip series integrated over the window [Pa s]
  std::optional<double> sph, foam;
};

/// Short-term peak wall pressure near the still-water level.
struct ShortTermRow {
  std::string solver;  ///< sph, foam, paper-sph, paper-flow3d
  double c0 = 0., st = 0.;
  std::optional<double> peak_pa, peak_abs_pa, y_m;
  std::optional<double> mean_pa;    ///< time mean over 6-10 ms of the peak near the still-water level
  std::optional<double> repro_rel;  ///< |peak(v0 x 1.01) - peak| / |peak|
  std::optional<double> ct_s;
  std::string status;  ///< "ok", "not reproducible", "not run (...)", or what the paper leaves unsaid
};

/// Run-up and cavitated area against time, both solvers on one time grid.
struct ShortTermSeries {
  std::vector<double> t;
  std::vector<double> sph_runup, foam_runup;  ///< highest wet point on the wall face [m] (NaN: no value)
  /// top of the highest water at least two particle spacings / cells thick at the wall [m]
  std::vector<double> sph_runup_thick, foam_runup_thick;
  std::vector<double> sph_area, foam_area;    ///< water area at the cavitation floor [m2/m]
};

/// One run of the scene (runs.csv): its solver, settings and cost.
struct RunRow {
  std::string solver, scene;
  std::string settings;  ///< the solver's settings in words
  double ct_s = 0.;
  long steps = 0;
  std::string source;  ///< the file or folder the run was read from
};

/// All tables of one scene: an acoustic scene ([physics] compressible) has
/// the very-short and short-term tables, an incompressible one the long term.
struct Tables {
  std::vector<VeryShortRow> very_short;
  std::vector<AgreementRow> wall_agreement;
  std::vector<ImpulseRow> impulse;
  std::vector<ShortTermRow> short_term;
  ShortTermSeries short_series;
  std::vector<LongTermRow> long_term;  ///< one row per run
  std::optional<EnergyBudget> energy;  ///< the SPH run's (long term)
  std::vector<DamBreakRow> dam_break;  ///< a tank with [experiment]: both solvers against it
};

/// Snapshot times that belong to the very short term (ST <= 10 h0 / c0).
[[nodiscard]] std::vector<double> very_short_times(const scene::Scene& s);

[[nodiscard]] Tables make_tables(const Inputs& in);

/// \brief Write the tables into dir: very_short.csv, wall_agreement.csv,
///        wall_impulse.csv, short_term.csv, runup.csv, cavitation.csv for an
///        acoustic scene, long_term.csv, energy.csv, runup.csv, gauges.csv
///        for an incompressible one (and dam_break.csv for a scene with
///        [experiment]); runs.csv (each run's
///        settings and CT), series_<solver>.csv (field peak, wall force, energy
///        or water volume, CT at each t),
///        wall_pressure_<solver>.csv for each series and tables.md. Each file
///        is written whole or not at all (temporary name, then rename).
void write_tables(const Inputs& in, const Tables& t, const std::filesystem::path& dir);

/// The runs.csv rows of the inputs' runs.
[[nodiscard]] std::vector<RunRow> run_rows(const Inputs& in);

/// Write text to path through a temporary file and a rename; throws on failure.
void write_file(const std::filesystem::path& path, const std::string& text);

}  // namespace impact::compare

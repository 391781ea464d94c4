/// \file experiment.hpp
/// \brief Dam breaks against experiment (SPEC 9): the measurements in the
///        repository's data/ (Martin & Moyce 1952, Koshizuka & Oka 1996,
///        Lobovsky et al. 2014) and each solver's run reduced to the same
///        dimensionless figures, the rows of dam_break.csv.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "impact/compare/record.hpp"
#include "impact/scene/scene.hpp"

namespace impact::compare {

/// \brief A curve, y against x (a measured one, or a run's series in the
///        experiment's variables).
struct Curve {
  std::vector<double> x, y;
};

/// \brief A reference data file: line 1 a comment naming its source, line 2
///        the column names, then rows of numbers.
struct DataFile {
  std::string source;              ///< line 1 without its leading '#'
  std::vector<std::string> names;  ///< line 2
  std::vector<Curve> columns;      ///< columns[k]: column k + 1 against column 0
};

/// \brief Read a reference data file; throws ReadError naming the file and
///        the line of a missing file, a missing header or a bad number.
[[nodiscard]] DataFile read_data_file(const std::filesystem::path& file);

/// \brief A wall-pressure sensor of Lobovsky et al. (2014) on the far wall.
struct Sensor {
  int number = 0;  ///< 1 to 4
  double y = 0.;   ///< height above the bed [m]
  /// p / (rho g H) against t sqrt(g / H): the median of the repeated runs
  /// (sensor 2) or the digitised curve (sensors 1, 3, 4).
  Curve p;
  std::optional<Curve> low, high;  ///< the 2.5 % and 97.5 % percentiles (sensor 2)
};

/// \brief The measurements of one experiment.
struct ExperimentData {
  scene::ExperimentName name = scene::ExperimentName::none;
  std::vector<std::string> files;  ///< "file: source" of each file read
  // Martin & Moyce (1952), n^2 = 2; Koshizuka & Oka (1996), the column L x 2L
  Curve front;      ///< Z = x / a against T = t sqrt(2 g / a) (Table 2)
  Curve residual;   ///< H = h / (2a) at the back wall against tau = t sqrt(g / a) (Table 6)
  Curve koshizuka;  ///< Z = x / L against T = t sqrt(2 g / L)
  // Lobovsky et al. (2014), H = 0.3 m
  std::vector<Sensor> sensors;  ///< sensors 1 to 4
};

/// \brief Read the files of experiment `name` from dir (the repository's
///        data/); throws ReadError naming a missing or malformed file.
[[nodiscard]] ExperimentData read_experiment(scene::ExperimentName name, const std::filesystem::path& dir);

/// Status limits, relative to the experiment: the front's T, the residual
/// height, the time of sensor 2's first peak.
inline constexpr double kFrontTol = 0.05, kResidualTol = 0.05, kPeakTimeTol = 0.03;
/// The surge front passes a gauge when the depth there first exceeds this
/// fraction of the column's height.
inline constexpr double kFrontLevel = 0.05;
/// The front's T at these Z = x / a, the residual height at these tau.
inline constexpr double kFrontZ[] = {2., 3., 4.};
/// Martin & Moyce's time origin: each of their runs was shifted so that the
/// front passes Z = 1.44 at T = 1.19 (the gate's opening is not t = 0);
/// front_T_origin sets a run's origin the same way (a gauge at x = 1.44 a).
inline constexpr double kOriginZ = 1.44, kOriginT = 1.19;
inline constexpr double kResidualTau[] = {1., 2., 3., 4., 5.};
/// The impact on a wall sensor: from the first time p / (rho g H) reaches
/// kImpactLevel to kImpactSpan later (in t sqrt(g / H)); its first peak is
/// the largest pressure in that window.
inline constexpr double kImpactLevel = 0.1, kImpactSpan = 0.5;
/// The window of the mean wall pressure after the impact, in t sqrt(g / H).
inline constexpr double kMeanFrom = 3., kMeanTo = 5.;

/// \brief The first peak of a series: its largest value within `span` after
///        the first time it reaches `level` (arrival), and when.
struct Peak {
  double arrival = 0., t = 0., p = 0.;
};
/// nullopt if f never reaches level; non-finite samples are passed over.
[[nodiscard]] std::optional<Peak> first_peak(const Curve& c, double level, double span);

/// \brief Where a run's surge front passes each of its gauges ahead of the
///        column (x > a): Z = x / a and the time T = t sqrt(g H) / a (Martin &
///        Moyce's n t sqrt(g / a), n^2 = H / a; t sqrt(2 g / a) for H = 2a), T
///        NaN where the depth never exceeded kFrontLevel H.
struct FrontPoint {
  double Z = 0., T = 0.;
};
[[nodiscard]] std::vector<FrontPoint> front_arrivals(const scene::Scene& s, const Record& r);

/// \brief A run's residual column height h / H at the back wall against
///        tau = t sqrt(g / a), from its gauge nearest the back wall; nullopt
///        when no gauge stands within a / 4 of it.
[[nodiscard]] std::optional<Curve> residual_height(const scene::Scene& s, const Record& r);

/// \brief A run's wall pressure at the probe at height y as p / (rho0 g H)
///        against t sqrt(g / H), a dry probe (no water in its kernel) reading
///        0; nullopt without a probe at y.
[[nodiscard]] std::optional<Curve> wall_pressure(const scene::Scene& s, const Record& r, double y);

/// \brief One row of dam_break.csv: one solver's figure against the experiment's.
struct DamBreakRow {
  std::string solver;  ///< sph or foam
  /// front_T, residual_height (Martin & Moyce); peak_p, peak_t, mean_3_5 (Lobovsky)
  std::string metric;
  double z_or_x = 0.;  ///< Z (front_T), tau (residual_height), the sensor's height [m] (Lobovsky)
  std::optional<double> measured, experiment, rel_err;
  std::string status;  ///< ok, off, reported, or why there is no measured value
};

/// \brief The rows of the scene's experiment for both solvers (a run that is
///        absent: its rows with the status "not run").
[[nodiscard]] std::vector<DamBreakRow> dam_break_rows(const scene::Scene& s, const ExperimentData& e,
                                                      const Record* sph, const Record* foam);

}  // namespace impact::compare

/// \file record.hpp
/// \brief One solver's run, read into the same record whatever wrote it, and
///        the window metrics the tables use.
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace impact::compare {

/// \brief Raised when a run's output is missing, truncated or incomplete.
class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A particle or cell snapshot of the pressure field.
struct Snapshot {
  double t = 0.;
  std::vector<double> x, y, p;
  std::vector<double> u, v;     ///< empty where the solver does not write them
  std::vector<unsigned> type;   ///< 0 = water; SPH 1 = wall, 2 = bed; OpenFOAM 3 = air (alpha < 0.5)
  std::vector<double> alpha;    ///< water fraction of each cell (OpenFOAM); empty for SPH
};

/// \brief A solver run sampled the suite's way (gauge pressure, SI units).
struct Record {
  std::string solver;                       ///< "sph" or "foam"
  std::string source;                       ///< file or folder read
  std::vector<double> heights;              ///< probe heights [m]
  std::vector<double> t;                    ///< sample times [s]
  std::vector<std::vector<double>> probe;   ///< probe[k][i]: pressure at heights[k], t[i]
  std::vector<double> p_max, p_max_x, p_max_y;  ///< field peak (gauge) and where, at t
  std::vector<double> wall_force;           ///< gauge-pressure force on the wall per width [N/m], at t
  std::vector<double> water_volume;         ///< water volume per width [m2] at t (OpenFOAM); empty for SPH
  std::vector<double> water_mass;           ///< water mass per width [kg/m] at t (OpenFOAM); empty for SPH
  std::vector<double> e_kinetic, e_potential, e_elastic;  ///< energy budget per width [J/m] at t (SPH); empty for OpenFOAM
  std::vector<double> e_inflow;             ///< energy brought in by the inflow so far, flow work included [J/m] (SPH)
  std::vector<double> e_removed;            ///< energy taken out by particles leaving the domain so far [J/m] (SPH)
  std::vector<double> mach, drho_max;       ///< largest |v| / c0 and |rho / rho0 - 1| of the fluid at t (SPH)
  std::vector<double> runup;                ///< highest wet point on the wall face [m] at t
  std::vector<double> runup_thick;          ///< top of the highest water two cells / spacings thick at the wall [m]
  std::vector<double> area_at_floor;        ///< water area at p <= p_vapour - p_atm [m2/m] at t
  std::vector<double> pair_min;             ///< nearest particle pair [m] at t (SPH); empty for OpenFOAM
  std::vector<double> gauge_x;              ///< x of the water-depth gauges [m] (the scene's [probes] gauges)
  std::vector<std::vector<double>> gauge_depth;  ///< gauge_depth[k][i]: water depth at gauge_x[k], t[i] [m]
  std::vector<Snapshot> snapshots;
  std::vector<double> ct;                   ///< computing time from the run's start at t [s]; empty if not recorded
  double ct_s = 0.;                         ///< computing time of the whole run [s]
  long steps = 0;
  std::string settings;                     ///< solver settings in words
  std::vector<std::string> warnings;        ///< what a reader of the results should know (e.g. a joined restart)
};

/// \brief Read an SPH run file; refuses a missing, unreadable or incomplete one.
[[nodiscard]] Record read_sph(const std::filesystem::path& file);

/// Linear interpolation of a sampled series at time ts (NaN outside).
[[nodiscard]] double at(const std::vector<double>& t, const std::vector<double>& f, double ts);

/// The first time f reaches `level` from below (linear between samples); NaN if never.
[[nodiscard]] double first_crossing(const std::vector<double>& t, const std::vector<double>& f, double level);

/// Time mean of f over [t0, t1] by the trapezoidal rule, interpolated at the
/// ends (irregular samples, such as a digitised curve's, weigh by their
/// spacing); NaN when the samples do not span [t0, t1] or one within is not finite.
[[nodiscard]] double time_mean(const std::vector<double>& t, const std::vector<double>& f, double t0, double t1);

/// Mean of f over the samples with t0 <= t <= t1 (NaN when the run does not
/// reach t1, its last sample more than one sample interval short of it, or
/// no finite sample is in the window).
[[nodiscard]] double window_mean(const std::vector<double>& t, const std::vector<double>& f, double t0, double t1);

/// \brief Difference of a series from a reference over a window, relative to a scale.
struct WindowError {
  double rms_rel = 0.;   ///< sqrt(mean (f - ref)^2) / scale
  double peak_rel = 0.;  ///< max |f - ref| / scale
  int samples = 0;
};
[[nodiscard]] WindowError window_error(const std::vector<double>& t, const std::vector<double>& f,
                                       const std::function<double(double)>& ref, double t0,
                                       double t1, double scale);

}  // namespace impact::compare

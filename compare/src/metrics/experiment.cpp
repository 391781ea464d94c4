/// \file experiment.cpp
#include "impact/compare/experiment.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "impact/compare/solvers.hpp"
#include "impact/scene/format.hpp"

namespace impact::compare {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The files in data/ (line 1 of each names its source; data/README.md).
constexpr const char* kMartinMoyceFront = "martin_moyce_n2_2_a2p25in_front_table2_ocellaris.csv";
constexpr const char* kMartinMoyceHeight = "martin_moyce_n2_2_a2p25in_height_table6_ocellaris.csv";
constexpr const char* kKoshizukaOka = "koshizuka_oka_1996_exp_surge_pysph_digitised.csv";
constexpr const char* kLobovskyBand = "lobovsky2014_H300_sensor2_percentiles_aquagpusph.csv";
struct DigitisedSensor {
  int number;
  double y;
  const char* file;
};
constexpr DigitisedSensor kLobovskyDigitised[] = {
    {1, 0.003, "lobovsky2014_H300_sensor1_z3mm_pysph_digitised.csv"},
    {3, 0.030, "lobovsky2014_H300_sensor3_z30mm_pysph_digitised.csv"},
    {4, 0.080, "lobovsky2014_H300_sensor4_z80mm_pysph_digitised.csv"},
};
constexpr double kLobovskyBandY = 0.015;  // sensor 2

// The experiments' set-ups (SPEC 9).
constexpr double kMartinMoyceN2 = 2.;  // the column's height over its width
constexpr double kLobovskyH = 0.3, kLobovskyColumn = 0.6, kLobovskyL = 1.61;

std::string g4(double v) { return fmt::format("{:.4g}", v); }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

/// How the scene's set-up differs from its experiment's; empty where it is
/// the same (Martin & Moyce's figures are dimensionless: any a will do).
std::string set_up_differs(const scene::Scene& s) {
  const auto& G = s.geometry;
  auto off = [](double v, double want) { return std::abs(v - want) > 1e-6 * want; };
  switch (s.experiment.name) {
    case scene::ExperimentName::martin_moyce:
      if (off(G.h0 / G.water_length(), kMartinMoyceN2))
        return "the column's height over its width is " + g4(G.h0 / G.water_length()) + ", the experiment's 2";
      break;
    case scene::ExperimentName::lobovsky:
      if (off(G.h0, kLobovskyH) || off(G.water_length(), kLobovskyColumn) || off(G.L, kLobovskyL))
        return "the column " + g4(G.water_length()) + " x " + g4(G.h0) + " m in a tank " + g4(G.L) +
               " m long, the experiment's 0.6 x 0.3 m in 1.61 m";
      break;
    case scene::ExperimentName::none: break;
  }
  return {};
}

/// A row with its values where they are finite, and the relative error where both are.
DamBreakRow make_row(const std::string& solver, const char* metric, double z_or_x, double measured,
                     double experiment) {
  DamBreakRow r{solver, metric, z_or_x, {}, {}, {}, ""};
  if (std::isfinite(measured)) r.measured = measured;
  if (std::isfinite(experiment)) r.experiment = experiment;
  if (r.measured && r.experiment && *r.experiment != 0.) r.rel_err = *r.measured / *r.experiment - 1.;
  return r;
}

/// The status of a row with both values: within `tol` of the experiment or
/// not; "reported" where the set-up is not the experiment's.
std::string judged(const DamBreakRow& r, double tol, const std::string& differs) {
  if (!differs.empty()) return "reported (" + differs + ")";
  if (!r.rel_err) return "no experiment value here";
  return std::abs(*r.rel_err) <= tol ? "ok" : "off";
}

/// The status of a value against the experiment's 2.5-97.5 % band [lo, hi].
std::string in_band(double v, double lo, double hi, const std::string& differs) {
  if (!differs.empty()) return "reported (" + differs + ")";
  const std::string band = "the 2.5-97.5 % band " + g4(lo) + "-" + g4(hi);
  return v >= lo && v <= hi ? "ok: inside " + band : "off: outside " + band;
}

/// Martin & Moyce: the front's T at each kFrontZ, the residual height at each kResidualTau.
void martin_moyce_rows(const scene::Scene& s, const ExperimentData& e, const std::string& solver, const Record* r,
                       const std::string& differs, std::vector<DamBreakRow>& out) {
  const auto& G = s.geometry;
  const double a = G.water_length(), H = G.h0;
  const double t_end = r && !r->t.empty() ? r->t.back() : 0.;
  const std::vector<FrontPoint> front = r ? front_arrivals(s, *r) : std::vector<FrontPoint>{};
  for (const double Z : kFrontZ) {
    const FrontPoint* p = nullptr;
    for (const FrontPoint& f : front)
      if (std::abs(f.Z - Z) <= 1e-3 * Z) p = &f;
    // The table's T at Z, linear between its rows (Z rises down the table).
    DamBreakRow row = make_row(solver, "front_T", Z, p ? p->T : kNaN, at(e.front.y, e.front.x, Z));
    if (!r) row.status = "not run";
    else if (!p) row.status = "no gauge at x = " + g4(Z) + " a = " + g4(Z * a) + " m";
    else if (!row.measured)
      row.status = "not reached by the run's end (T = " + g4(t_end * std::sqrt(s.fluid.g * H) / a) + ")";
    else row.status = judged(row, kFrontTol, differs);
    out.push_back(row);
  }
  // The same on Martin & Moyce's time origin (T = 1.19 at Z = 1.44).
  const FrontPoint* origin = nullptr;
  for (const FrontPoint& f : front)
    if (std::abs(f.Z - kOriginZ) <= 1e-3 * kOriginZ && std::isfinite(f.T)) origin = &f;
  for (const double Z : kFrontZ) {
    const FrontPoint* p = nullptr;
    for (const FrontPoint& f : front)
      if (std::abs(f.Z - Z) <= 1e-3 * Z) p = &f;
    const double T = p && origin ? p->T - origin->T + kOriginT : kNaN;
    DamBreakRow row = make_row(solver, "front_T_origin", Z, T, at(e.front.y, e.front.x, Z));
    if (!r) row.status = "not run";
    else if (!origin) row.status = "no front at a gauge at x = " + g4(kOriginZ) + " a = " + g4(kOriginZ * a) + " m";
    else if (!row.measured) row.status = "not reached by the run's end";
    else row.status = judged(row, kFrontTol, differs);
    out.push_back(row);
  }
  const std::optional<Curve> h = r ? residual_height(s, *r) : std::nullopt;
  for (const double tau : kResidualTau) {
    DamBreakRow row = make_row(solver, "residual_height", tau, h ? at(h->x, h->y, tau) : kNaN,
                               at(e.residual.x, e.residual.y, tau));
    if (!r) row.status = "not run";
    else if (!h) row.status = "no gauge within a/4 of the back wall";
    else if (!row.measured)
      row.status = "not reached (the run ends at tau = " + g4(t_end * std::sqrt(s.fluid.g / a)) + ")";
    else row.status = judged(row, kResidualTol, differs);
    out.push_back(row);
  }
}

/// Lobovsky et al.: each sensor's first peak and when, and the mean over
/// kMeanFrom-kMeanTo; sensor 2 against its band, the others reported.
void lobovsky_rows(const scene::Scene& s, const ExperimentData& e, const std::string& solver, const Record* r,
                   const std::string& differs, std::vector<DamBreakRow>& out) {
  const double tH = std::sqrt(s.fluid.g / s.geometry.h0);  // t sqrt(g / H) per second
  const std::string end = r && !r->t.empty() ? g4(r->t.back() * tH) : "0";
  for (const Sensor& sn : e.sensors) {
    const std::optional<Curve> c = r ? wall_pressure(s, *r, sn.y) : std::nullopt;
    const std::optional<Peak> got = c ? first_peak(*c, kImpactLevel, kImpactSpan) : std::nullopt;
    const std::optional<Peak> want = first_peak(sn.p, kImpactLevel, kImpactSpan);
    std::string why;  // why there is no measured value
    if (!r) why = "not run";
    else if (!c) why = "no probe at y = " + g4(sn.y) + " m";
    const bool band = sn.low && sn.high;

    std::string peak_why = why;
    if (why.empty() && !got) peak_why = "no impact (p / (rho g H) never reaches " + g4(kImpactLevel) + ")";
    else if (why.empty() && c->x.back() < got->arrival + kImpactSpan)
      peak_why = "the run ends within the impact window (t sqrt(g/H) = " + end + ")";
    const bool peaked = peak_why.empty();
    const Peak run_peak = peaked ? *got : Peak{kNaN, kNaN, kNaN};
    DamBreakRow p = make_row(solver, "peak_p", sn.y, run_peak.p, want ? want->p : kNaN);
    DamBreakRow t = make_row(solver, "peak_t", sn.y, run_peak.t, want ? want->t : kNaN);
    if (!peaked) {
      p.status = t.status = peak_why;
    } else if (!band) {
      p.status = t.status = "reported";
    } else {
      const auto lo = first_peak(*sn.low, kImpactLevel, kImpactSpan), hi = first_peak(*sn.high, kImpactLevel, kImpactSpan);
      p.status = lo && hi ? in_band(run_peak.p, lo->p, hi->p, differs) : "no band at the peak";
      t.status = judged(t, kPeakTimeTol, differs);
    }
    out.push_back(p);
    out.push_back(t);

    const double m = c ? time_mean(c->x, c->y, kMeanFrom, kMeanTo) : kNaN;
    DamBreakRow mean = make_row(solver, "mean_3_5", sn.y, m, time_mean(sn.p.x, sn.p.y, kMeanFrom, kMeanTo));
    if (!why.empty()) mean.status = why;
    else if (!mean.measured) mean.status = "not reached (the run ends at t sqrt(g/H) = " + end + ")";
    else if (!band) mean.status = "reported";
    else
      mean.status = in_band(m, time_mean(sn.low->x, sn.low->y, kMeanFrom, kMeanTo),
                            time_mean(sn.high->x, sn.high->y, kMeanFrom, kMeanTo), differs);
    out.push_back(mean);
  }
}

}  // namespace

DataFile read_data_file(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw ReadError(file.string() + ": cannot open (reference data; the repository's data/ holds it)");
  DataFile d;
  std::string line;
  if (!std::getline(in, line) || line.rfind('#', 0) != 0)
    throw ReadError(file.string() + ":1: expected a comment naming the data's source");
  d.source = line.substr(std::min(line.size(), line.find_first_not_of("# ")));
  if (!std::getline(in, line) || line.empty()) throw ReadError(file.string() + ":2: expected the column names");
  d.names = split(line);
  if (d.names.size() < 2) throw ReadError(file.string() + ":2: expected at least two columns");
  d.columns.assign(d.names.size() - 1, {});
  for (int n = 3; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    if (f.size() != d.names.size())
      throw ReadError(file.string() + ":" + std::to_string(n) + ": " + std::to_string(f.size()) + " fields, expected " +
                      std::to_string(d.names.size()));
    std::vector<double> v;
    for (const std::string& s : f) {
      char* e = nullptr;
      errno = 0;
      const double x = std::strtod(s.c_str(), &e);
      if (s.empty() || *e != '\0' || errno != 0 || !std::isfinite(x))
        throw ReadError(file.string() + ":" + std::to_string(n) + ": '" + s + "' is not a number");
      v.push_back(x);
    }
    if (!d.columns[0].x.empty() && v[0] < d.columns[0].x.back())
      throw ReadError(file.string() + ":" + std::to_string(n) + ": the first column must not decrease");
    for (std::size_t k = 1; k < v.size(); ++k) {
      d.columns[k - 1].x.push_back(v[0]);
      d.columns[k - 1].y.push_back(v[k]);
    }
  }
  if (d.columns[0].x.size() < 2) throw ReadError(file.string() + ": fewer than two rows of numbers");
  return d;
}

ExperimentData read_experiment(scene::ExperimentName name, const fs::path& dir) {
  ExperimentData e;
  e.name = name;
  auto read = [&](const char* file, std::size_t columns) {
    DataFile d = read_data_file(dir / file);
    if (d.columns.size() != columns)
      throw ReadError((dir / file).string() + ": " + std::to_string(d.columns.size() + 1) + " columns, expected " +
                      std::to_string(columns + 1));
    e.files.push_back(std::string(file) + ": " + d.source);
    return d;
  };
  switch (name) {
    case scene::ExperimentName::none: break;
    case scene::ExperimentName::martin_moyce:
      e.front = read(kMartinMoyceFront, 1).columns[0];
      e.residual = read(kMartinMoyceHeight, 1).columns[0];
      e.koshizuka = read(kKoshizukaOka, 1).columns[0];
      break;
    case scene::ExperimentName::lobovsky: {
      const DataFile band = read(kLobovskyBand, 3);  // 2.5 %, median, 97.5 %
      for (const DigitisedSensor& d : kLobovskyDigitised) {
        if (d.number == 3) e.sensors.push_back({2, kLobovskyBandY, band.columns[1], band.columns[0], band.columns[2]});
        e.sensors.push_back({d.number, d.y, read(d.file, 1).columns[0], std::nullopt, std::nullopt});
      }
      break;
    }
  }
  return e;
}

std::optional<Peak> first_peak(const Curve& c, double level, double span) {
  const double arrival = first_crossing(c.x, c.y, level);
  if (!std::isfinite(arrival)) return std::nullopt;
  Peak p{arrival, arrival, level};
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (c.x[i] >= arrival && c.x[i] <= arrival + span && c.y[i] > p.p) {
      p.t = c.x[i];
      p.p = c.y[i];
    }
  return p;
}

std::vector<FrontPoint> front_arrivals(const scene::Scene& s, const Record& r) {
  const double a = s.geometry.water_length(), H = s.geometry.h0;
  const double T_per_s = std::sqrt(s.fluid.g * H) / a;
  std::vector<FrontPoint> out;
  for (std::size_t k = 0; k < r.gauge_x.size() && k < r.gauge_depth.size(); ++k)
    if (r.gauge_x[k] > a)
      out.push_back({r.gauge_x[k] / a, first_crossing(r.t, r.gauge_depth[k], kFrontLevel * H) * T_per_s});
  return out;
}

std::optional<Curve> residual_height(const scene::Scene& s, const Record& r) {
  const double a = s.geometry.water_length();
  std::optional<std::size_t> k;
  for (std::size_t j = 0; j < r.gauge_x.size() && j < r.gauge_depth.size(); ++j)
    if (r.gauge_x[j] <= 0.25 * a && (!k || r.gauge_x[j] < r.gauge_x[*k])) k = j;
  if (!k) return std::nullopt;
  Curve c;
  const double tau_per_s = std::sqrt(s.fluid.g / a);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    c.x.push_back(r.t[i] * tau_per_s);
    c.y.push_back(r.gauge_depth[*k][i] / s.geometry.h0);
  }
  return c;
}

std::optional<Curve> wall_pressure(const scene::Scene& s, const Record& r, double y) {
  const double scale = s.fluid.rho0 * s.fluid.g * s.geometry.h0, t_per_s = std::sqrt(s.fluid.g / s.geometry.h0);
  for (std::size_t k = 0; k < r.heights.size() && k < r.probe.size(); ++k) {
    if (std::abs(r.heights[k] - y) > 1e-9 + 1e-6 * y) continue;
    Curve c;
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      c.x.push_back(r.t[i] * t_per_s);
      c.y.push_back(std::isfinite(r.probe[k][i]) ? r.probe[k][i] / scale : 0.);
    }
    return c;
  }
  return std::nullopt;
}

std::vector<DamBreakRow> dam_break_rows(const scene::Scene& s, const ExperimentData& e, const Record* sph,
                                        const Record* foam) {
  std::vector<DamBreakRow> out;
  const std::string differs = set_up_differs(s);
  for (const auto& [solver, r] : {std::pair{"sph", sph}, std::pair{"foam", foam}}) {
    if (e.name == scene::ExperimentName::martin_moyce) martin_moyce_rows(s, e, solver, r, differs, out);
    if (e.name == scene::ExperimentName::lobovsky) lobovsky_rows(s, e, solver, r, differs, out);
  }
  return out;
}

}  // namespace impact::compare

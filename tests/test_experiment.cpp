/// \file test_experiment.cpp
/// \brief Dam breaks against experiment: the metrics of dam_break.csv on
///        synthetic runs whose answers are known in closed form (a gauge whose
///        depth rises linearly, a pressure pulse of known peak and mean), the
///        interpolation in the experiment's tables, the statuses, and the
///        reference files in data/ against the figures SPEC 9 quotes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "impact/compare/check.hpp"
#include "impact/compare/columns.hpp"
#include "impact/compare/experiment.hpp"
#include "impact/compare/record.hpp"
#include "impact/compare/summary.hpp"
#include "impact/scene/scene.hpp"

using namespace impact;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(IMPACT_SOURCE_DIR) / "data";

scene::Scene martin_moyce() { return scene::load(IMPACT_SOURCE_DIR "/scenes/dambreak-martin-moyce.toml"); }
scene::Scene lobovsky() { return scene::load(IMPACT_SOURCE_DIR "/scenes/dambreak-lobovsky.toml"); }

/// A run sampled every dt to t_end with no gauges or probes yet.
compare::Record run(const std::string& solver, double dt, double t_end) {
  compare::Record r;
  r.solver = solver;
  for (int i = 0; i * dt <= t_end * (1. + 1e-12); ++i) r.t.push_back(i * dt);
  return r;
}

/// A gauge at x whose depth is 0 until t0, then rises at `rate` [m/s].
void add_ramp_gauge(compare::Record& r, double x, double t0, double rate) {
  r.gauge_x.push_back(x);
  r.gauge_depth.emplace_back();
  for (double t : r.t) r.gauge_depth.back().push_back(t > t0 ? rate * (t - t0) : 0.);
}

const compare::DamBreakRow& find(const std::vector<compare::DamBreakRow>& rows, const std::string& solver,
                                 const std::string& metric, double z) {
  for (const auto& r : rows)
    if (r.solver == solver && r.metric == metric && std::abs(r.z_or_x - z) < 1e-9) return r;
  throw std::runtime_error("no row " + solver + " " + metric + " " + std::to_string(z));
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("impact-experiment-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Experiment, SeriesHelpersInClosedForm) {
  // A linear ramp crosses a level where the line does, between samples too.
  const std::vector<double> t{0., 1., 2., 3.}, f{0., 0., 2., 4.};
  EXPECT_DOUBLE_EQ(compare::first_crossing(t, f, 0.5), 1.25);
  EXPECT_TRUE(std::isnan(compare::first_crossing(t, f, 5.)));
  // The time mean of f = t over [3, 5] is 4 on any grid; a vertical step
  // (two samples at one time, as digitised curves have) adds nothing.
  const std::vector<double> ti{2.5, 2.9, 3.7, 3.7, 4.05, 5.5}, fi{2.5, 2.9, 3.7, 3.7, 4.05, 5.5};
  EXPECT_NEAR(compare::time_mean(ti, fi, 3., 5.), 4., 1e-12);
  const std::vector<double> ts{0., 1., 1., 2.}, fs{0., 0., 1., 1.};  // a step 0 -> 1 at t = 1
  EXPECT_NEAR(compare::time_mean(ts, fs, 0.5, 2.), 1. / 1.5, 1e-12);
  EXPECT_TRUE(std::isnan(compare::time_mean(ti, fi, 3., 6.)));  // beyond the samples
}

TEST(Experiment, FirstPeakAndMeanOfASyntheticPulse) {
  // 0 to t = 2, up linearly to 2 at t = 2.6, down to 0.5 at t = 3, then
  // 0.5 + 0.25 sin(pi (t - 3)): the level 0.1 is reached at 2.03, the peak is
  // 2 at 2.6 (within a span of 0.6 after it), and the mean over [3, 5] (a
  // whole period of the sine) is 0.5.
  compare::Curve c;
  for (int i = 0; i <= 700; ++i) {
    const double t = 0.01 * i;
    c.x.push_back(t);
    c.y.push_back(t <= 2. ? 0. : t <= 2.6 ? 2. * (t - 2.) / 0.6 : t <= 3. ? 2. - 1.5 * (t - 2.6) / 0.4
                                                                        : 0.5 + 0.25 * std::sin(M_PI * (t - 3.)));
  }
  const auto p = compare::first_peak(c, 0.1, 0.6);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->arrival, 2.03, 1e-12);
  EXPECT_NEAR(p->t, 2.6, 1e-12);
  EXPECT_NEAR(p->p, 2., 1e-12);
  EXPECT_NEAR(compare::time_mean(c.x, c.y, 3., 5.), 0.5, 1e-4);  // trapezoidal error of the sine, dt = 0.01
  EXPECT_FALSE(compare::first_peak(c, 3., 0.6));                   // never that high
  // A span too short to hold the peak gives the largest value within it.
  EXPECT_NEAR(compare::first_peak(c, 0.1, 0.405)->t, 2.43, 1e-12);
  // A later, higher peak outside the window is not the first peak.
  c.y[650] = 5.;
  EXPECT_NEAR(compare::first_peak(c, 0.1, 0.6)->p, 2., 1e-12);
}

TEST(Experiment, MartinMoyceFrontAndResidualHeight) {
  const scene::Scene s = martin_moyce();
  const double a = s.geometry.water_length(), H = s.geometry.h0, g = s.fluid.g;
  ASSERT_NEAR(H / a, 2., 1e-9);
  const double T_per_s = std::sqrt(g * H) / a, tau_per_s = std::sqrt(g / a);
  // A table of the front that is linear, T = Z - 0.5, and a residual height
  // table H = 1 - 0.1 tau: its values at Z = 2, 3, 4 and tau = 1..5 in closed form.
  compare::ExperimentData e;
  e.name = scene::ExperimentName::martin_moyce;
  e.front = {{0.5, 1.5, 2.5, 3.5, 4.5}, {1., 2., 3., 4., 5.}};
  e.residual = {{0., 6.}, {1., 0.4}};
  // The run's gauges: depth rising at 1 m/s from t0, so the 5 % crossing is
  // at t0 + 0.05 H exactly; t0 puts the front's T at 1.04, 1.06 and 0.9 times
  // the table's (ok, off, off).
  const double want[] = {1.5 * 1.04, 2.5 * 1.06, 3.5 * 0.9};
  compare::Record r = run("sph", 1e-3, 0.42);
  for (int k = 0; k < 3; ++k) add_ramp_gauge(r, (2. + k) * a, want[k] / T_per_s - compare::kFrontLevel * H, 1.);
  // The gauge of Martin & Moyce's time origin (Z = 1.44), the front there at
  // T = 1: front_T_origin is front_T shifted by 1.19 - 1.
  add_ramp_gauge(r, compare::kOriginZ * a, 1. / T_per_s - compare::kFrontLevel * H, 1.);
  // The back-wall gauge at 0.1 a: h = H (1 - 0.115 tau) with tau = t sqrt(g / a).
  r.gauge_x.push_back(0.1 * a);
  r.gauge_depth.emplace_back();
  for (double t : r.t) r.gauge_depth.back().push_back(H * (1. - 0.115 * t * tau_per_s));

  const auto rows = compare::dam_break_rows(s, e, &r, nullptr);
  for (int k = 0; k < 3; ++k) {
    const auto& row = find(rows, "sph", "front_T", 2. + k);
    ASSERT_TRUE(row.measured && row.experiment && row.rel_err) << row.status;
    EXPECT_NEAR(*row.measured, want[k], 1e-9);
    EXPECT_NEAR(*row.experiment, 1.5 + k, 1e-12);
    EXPECT_EQ(row.status, k == 0 ? "ok" : "off");
  }
  for (int k = 0; k < 3; ++k) {
    const auto& row = find(rows, "sph", "front_T_origin", 2. + k);
    ASSERT_TRUE(row.measured && row.experiment) << row.status;
    EXPECT_NEAR(*row.measured, want[k] - 1. + compare::kOriginT, 1e-9);
    EXPECT_NEAR(*row.experiment, 1.5 + k, 1e-12);
  }
  for (double tau : compare::kResidualTau) {
    const auto& row = find(rows, "sph", "residual_height", tau);
    ASSERT_TRUE(row.measured && row.experiment) << row.status;
    EXPECT_NEAR(*row.measured, 1. - 0.115 * tau, 1e-9);  // linear between samples
    EXPECT_NEAR(*row.experiment, 1. - 0.1 * tau, 1e-12);
    EXPECT_NEAR(*row.rel_err, (1. - 0.115 * tau) / (1. - 0.1 * tau) - 1., 1e-9);
    EXPECT_EQ(row.status, std::abs(*row.rel_err) <= compare::kResidualTol ? "ok" : "off");
  }
  EXPECT_EQ(find(rows, "sph", "residual_height", 2.).status, "ok");   // -3.75 %
  EXPECT_EQ(find(rows, "sph", "residual_height", 3.).status, "off");  // -6.4 %
  // The absent solver: every row there, no measured value, saying why.
  for (const auto& row : rows)
    if (row.solver == "foam") {
      EXPECT_FALSE(row.measured);
      EXPECT_EQ(row.status, "not run");
    }
  for (const char* solver : {"sph", "foam"}) {
    int front = 0, residual = 0;
    for (const auto& row : rows) {
      front += row.solver == solver && row.metric == "front_T";
      residual += row.solver == solver && row.metric == "residual_height";
    }
    EXPECT_EQ(front, 3) << solver;
    EXPECT_EQ(residual, 5) << solver;
  }
}

TEST(Experiment, MartinMoyceRowsSayWhyAValueIsMissing) {
  const scene::Scene s = martin_moyce();
  const double a = s.geometry.water_length();
  compare::ExperimentData e;
  e.name = scene::ExperimentName::martin_moyce;
  e.front = {{0.5, 4.5}, {1., 5.}};
  e.residual = {{0., 6.}, {1., 0.4}};
  // A run to 0.1 s (tau 1.3) whose front passes Z = 2, never Z = 3, has no
  // gauge at Z = 4 and none at the back wall.
  compare::Record r = run("foam", 1e-3, 0.1);
  add_ramp_gauge(r, 2. * a, 0.02, 1.);
  add_ramp_gauge(r, 3. * a, 1., 1.);
  const auto rows = compare::dam_break_rows(s, e, nullptr, &r);
  EXPECT_TRUE(find(rows, "foam", "front_T", 2.).measured);
  EXPECT_FALSE(find(rows, "foam", "front_T", 3.).measured);
  EXPECT_EQ(find(rows, "foam", "front_T", 3.).status.rfind("not reached by the run's end", 0), 0u);
  EXPECT_EQ(find(rows, "foam", "front_T", 4.).status.rfind("no gauge at x = 4 a", 0), 0u);
  EXPECT_EQ(find(rows, "foam", "residual_height", 1.).status, "no gauge within a/4 of the back wall");
  // With the back-wall gauge, tau = 2 lies beyond the run.
  add_ramp_gauge(r, 0.05 * a, 0., 0.);
  const auto again = compare::dam_break_rows(s, e, nullptr, &r);
  EXPECT_TRUE(find(again, "foam", "residual_height", 1.).measured);
  EXPECT_EQ(find(again, "foam", "residual_height", 2.).status.rfind("not reached (the run ends at tau = 1.31", 0), 0u);
}

TEST(Experiment, LobovskyPeakAndMeanAgainstTheBand) {
  const scene::Scene s = lobovsky();
  const double H = s.geometry.h0, g = s.fluid.g, rho = s.fluid.rho0;
  const double t_per_s = std::sqrt(g / H);
  // Sensor 2's band: triangles peaking at 1.7 / 1.8 / 2.0 at t sqrt(g/H) = 2.6,
  // then flat at 0.5 / 0.6 / 0.7 (the means over [3, 5]).
  auto pulse = [](double peak, double at, double rest) {
    compare::Curve c;
    for (int i = 0; i <= 700; ++i) {
      const double x = 0.01 * i;
      c.x.push_back(x);
      c.y.push_back(x <= at - 0.3 ? 0. : x <= at ? peak * (x - at + 0.3) / 0.3 : x <= at + 0.3 ? peak + (rest - peak) * (x - at) / 0.3 : rest);
    }
    return c;
  };
  compare::ExperimentData e;
  e.name = scene::ExperimentName::lobovsky;
  e.sensors.push_back({2, 0.015, pulse(1.8, 2.6, 0.6), pulse(1.7, 2.6, 0.5), pulse(2.0, 2.6, 0.7)});
  e.sensors.push_back({3, 0.030, pulse(1.5, 2.8, 0.6), std::nullopt, std::nullopt});
  // Two runs: SPH peaks at 1.9 at 2.65 and settles at 0.65 (all inside);
  // OpenFOAM peaks at 2.2 at 2.9 and settles at 0.8 (all outside). Their
  // probes at the sensors' heights hold the pulse in pascals against seconds.
  auto with_probe = [&](const std::string& solver, const compare::Curve& c, bool sensor3) {
    compare::Record r = run(solver, 1e-3, 1.05);
    r.heights = {0.003, 0.015};
    if (sensor3) r.heights.push_back(0.03);
    r.probe.assign(r.heights.size(), {});
    for (auto& p : r.probe)
      for (double t : r.t) p.push_back(rho * g * H * compare::at(c.x, c.y, t * t_per_s));
    return r;
  };
  const compare::Record sph = with_probe("sph", pulse(1.9, 2.65, 0.65), true);
  const compare::Record foam = with_probe("foam", pulse(2.2, 2.9, 0.8), false);
  const auto rows = compare::dam_break_rows(s, e, &sph, &foam);

  const auto& p = find(rows, "sph", "peak_p", 0.015);
  ASSERT_TRUE(p.measured && p.experiment) << p.status;
  EXPECT_NEAR(*p.measured, 1.9, 0.02);  // sampled every 1e-3 s: 0.0057 in t sqrt(g/H), on a slope of 6.3
  EXPECT_NEAR(*p.experiment, 1.8, 1e-12);
  EXPECT_EQ(p.status, "ok: inside the 2.5-97.5 % band 1.7-2");
  const auto& t = find(rows, "sph", "peak_t", 0.015);
  EXPECT_NEAR(*t.measured, 2.65, 6e-3);
  EXPECT_NEAR(*t.experiment, 2.6, 1e-12);
  EXPECT_EQ(t.status, "ok");  // +1.9 %
  const auto& m = find(rows, "sph", "mean_3_5", 0.015);
  EXPECT_NEAR(*m.measured, 0.65, 1e-9);
  EXPECT_NEAR(*m.experiment, 0.6, 1e-12);
  EXPECT_EQ(m.status, "ok: inside the 2.5-97.5 % band 0.5-0.7");

  EXPECT_EQ(find(rows, "foam", "peak_p", 0.015).status, "off: outside the 2.5-97.5 % band 1.7-2");
  EXPECT_EQ(find(rows, "foam", "peak_t", 0.015).status, "off");  // +11.5 %
  EXPECT_EQ(find(rows, "foam", "mean_3_5", 0.015).status, "off: outside the 2.5-97.5 % band 0.5-0.7");
  // Sensor 3 has no band: reported; OpenFOAM has no probe there.
  EXPECT_EQ(find(rows, "sph", "peak_p", 0.03).status, "reported");
  EXPECT_NEAR(*find(rows, "sph", "peak_p", 0.03).experiment, 1.5, 1e-12);
  EXPECT_EQ(find(rows, "foam", "mean_3_5", 0.03).status, "no probe at y = 0.03 m");
  EXPECT_FALSE(find(rows, "foam", "mean_3_5", 0.03).measured);
  EXPECT_EQ(rows.size(), 2u * 2u * 3u);
}

TEST(Experiment, LobovskyRunThatStopsBeforeTheWindows) {
  const scene::Scene s = lobovsky();
  compare::ExperimentData e;
  e.name = scene::ExperimentName::lobovsky;
  e.sensors.push_back({1, 0.003, {{0., 7.}, {0., 0.}}, std::nullopt, std::nullopt});
  // A dry run to 0.3 s: never an impact, never at t sqrt(g/H) = 5.
  compare::Record r = run("sph", 1e-3, 0.3);
  r.heights = {0.003};
  r.probe.assign(1, std::vector<double>(r.t.size(), std::nan("")));  // dry: no water in the kernel
  const auto rows = compare::dam_break_rows(s, e, &r, nullptr);
  EXPECT_EQ(find(rows, "sph", "peak_p", 0.003).status, "no impact (p / (rho g H) never reaches 0.1)");
  EXPECT_EQ(find(rows, "sph", "mean_3_5", 0.003).status.rfind("not reached (the run ends at t sqrt(g/H) = 1.7", 0), 0u);
}

TEST(Experiment, SetUpOtherThanTheExperimentsIsOnlyReported) {
  // The scene's column is Martin & Moyce's shape (n^2 = 2): judged; stretched
  // to n^2 = 3 it is reported, not judged.
  scene::Scene s = martin_moyce();
  compare::ExperimentData e;
  e.name = scene::ExperimentName::martin_moyce;
  e.front = {{0.5, 4.5}, {1., 5.}};
  e.residual = {{0., 6.}, {1., 0.4}};
  compare::Record r = run("sph", 1e-3, 0.42);
  add_ramp_gauge(r, 2. * s.geometry.water_length(), 0.05, 1.);
  const std::string judged = find(compare::dam_break_rows(s, e, &r, nullptr), "sph", "front_T", 2.).status;
  EXPECT_TRUE(judged == "ok" || judged == "off") << judged;
  s.geometry.h0 = 3. * s.geometry.water_length();
  EXPECT_EQ(find(compare::dam_break_rows(s, e, &r, nullptr), "sph", "front_T", 2.).status,
            "reported (the column's height over its width is 3, the experiment's 2)");
}

TEST(Experiment, DataFilesHoldWhatSpecQuotes) {
  // SPEC 9: Martin & Moyce's front at Z = 3.00 is T = 2.51 (a row of Table 2);
  // Z = 4 lies between (3.89, 3.11) and (4.11, 3.33): T = 3.22.
  const auto mm = compare::read_experiment(scene::ExperimentName::martin_moyce, kData);
  EXPECT_NEAR(compare::at(mm.front.y, mm.front.x, 3.), 2.51, 1e-12);
  EXPECT_NEAR(compare::at(mm.front.y, mm.front.x, 4.), 3.22, 1e-9);
  EXPECT_EQ(mm.residual.x.back(), 7.4);  // Table 6 runs to tau = 7.4
  EXPECT_GE(mm.koshizuka.x.size(), 5u);
  ASSERT_EQ(mm.files.size(), 3u);
  EXPECT_NE(mm.files[0].find("Martin & Moyce (1952)"), std::string::npos);
  // Sensor 2: the median's first peak 1.87 at 2.60, the band's 1.77 to 2.03,
  // the median's mean over [3, 5] 0.62.
  const auto lo = compare::read_experiment(scene::ExperimentName::lobovsky, kData);
  ASSERT_EQ(lo.sensors.size(), 4u);
  const compare::Sensor& s2 = lo.sensors[1];
  EXPECT_EQ(s2.number, 2);
  EXPECT_DOUBLE_EQ(s2.y, 0.015);
  ASSERT_TRUE(s2.low && s2.high);
  const auto med = compare::first_peak(s2.p, compare::kImpactLevel, compare::kImpactSpan);
  ASSERT_TRUE(med);
  EXPECT_NEAR(med->p, 1.87, 0.005);
  EXPECT_NEAR(med->t, 2.60, 0.005);
  EXPECT_NEAR(compare::first_peak(*s2.low, compare::kImpactLevel, compare::kImpactSpan)->p, 1.77, 0.005);
  EXPECT_NEAR(compare::first_peak(*s2.high, compare::kImpactLevel, compare::kImpactSpan)->p, 2.03, 0.005);
  EXPECT_NEAR(compare::time_mean(s2.p.x, s2.p.y, 3., 5.), 0.62, 0.005);
  for (int k : {0, 2, 3}) EXPECT_FALSE(lo.sensors[k].low);
}

TEST(Experiment, MalformedDataFilesAreRefusedByLine) {
  const fs::path d = temp_dir("bad");
  std::ofstream(d / "no_source.csv") << "T,Z\n1,2\n2,3\n";
  std::ofstream(d / "bad_number.csv") << "# source\nT,Z\n1,2\n2,x\n";
  std::ofstream(d / "short_row.csv") << "# source\nT,Z\n1,2\n2\n";
  std::ofstream(d / "backwards.csv") << "# source\nT,Z\n2,2\n1,3\n";
  auto error_of = [&](const char* f) {
    try {
      (void)compare::read_data_file(d / f);
    } catch (const compare::ReadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("no_source.csv").find("no_source.csv:1: expected a comment"), std::string::npos);
  EXPECT_NE(error_of("bad_number.csv").find("bad_number.csv:4: 'x' is not a number"), std::string::npos);
  EXPECT_NE(error_of("short_row.csv").find("short_row.csv:4: 1 fields, expected 2"), std::string::npos);
  EXPECT_NE(error_of("backwards.csv").find("backwards.csv:4: the first column must not decrease"), std::string::npos);
  EXPECT_NE(error_of("missing.csv").find("missing.csv: cannot open"), std::string::npos);
  // A data folder without the experiment's files names the one it looked for.
  try {
    (void)compare::read_experiment(scene::ExperimentName::lobovsky, d);
    ADD_FAILURE() << "no error";
  } catch (const compare::ReadError& e) {
    EXPECT_NE(std::string(e.what()).find("lobovsky2014_H300_sensor2_percentiles_aquagpusph.csv"), std::string::npos);
  }
  fs::remove_all(d);
}

TEST(Experiment, DamBreakCsvReadsBackAsWritten) {
  const std::vector<compare::DamBreakRow> rows{
      {"sph", "front_T", 2., 1.8, 1.73, 1.8 / 1.73 - 1., "ok"},
      {"foam", "peak_p", 0.015, std::nullopt, 1.87, std::nullopt, "not run"},
  };
  const std::string csv = compare::columns::csv(compare::columns::dam_break, rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "solver,metric,z_or_x,measured,experiment,rel_err,status");
  const fs::path d = temp_dir("csv");
  std::ofstream(d / "dam_break.csv") << csv;
  const auto back = compare::columns::read(compare::columns::dam_break, d / "dam_break.csv");
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].solver, rows[i].solver);
    EXPECT_EQ(back[i].metric, rows[i].metric);
    EXPECT_DOUBLE_EQ(back[i].z_or_x, rows[i].z_or_x);
    EXPECT_EQ(back[i].measured.has_value(), rows[i].measured.has_value());
    EXPECT_EQ(back[i].status, rows[i].status);
  }
  EXPECT_NEAR(*back[0].rel_err, *rows[0].rel_err, 1e-9);  // 10 significant digits
  const std::string md = compare::columns::markdown(compare::columns::dam_break, back);
  EXPECT_NE(md.find("| SPH | front_T | 2 | 1.8 | 1.73 | +4.0 % | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("| OpenFOAM | peak_p | 0.015 | - | 1.87 | - | not run |"), std::string::npos) << md;
  fs::remove_all(d);
}

TEST(Experiment, ReportAndCheckOfADamBreakFolder) {
  // A dam break's folder as compare report leaves it: REPORT.md has its rows
  // under "Against experiment"; check holds it to none of the long term's
  // targets (the bore's, the run-up of the two solvers), a jet's folder to the run-up.
  const fs::path d = temp_dir("report"), tank = d / "tank", jet = d / "jet";
  fs::create_directories(tank);
  fs::create_directories(jet);
  const std::string head = "solver,fr,regime,runup_m,runup_t_s,h1_m,h1_theory_m,bore_speed_mps,bore_speed_theory_mps,"
                           "wall_force_npm,ref_force_npm,ct_s,status\n";
  std::ofstream(tank / "long_term.csv") << head << "sph,0,dam break,0.1,,,,,,,,1,\"ok\"\nfoam,0,dam break,0.3,,,,,,,,1,\"ok\"\n";
  std::ofstream(jet / "long_term.csv") << head << "sph,3,jet,0.1,,,,,,,,1,\"ok\"\nfoam,3,jet,0.3,,,,,,,,1,\"ok\"\n";
  for (const fs::path& p : {tank, jet}) std::ofstream(p / "runs.csv") << "solver,scene,settings,ct_s,steps,source\n";
  // the scenes the folders were made from (compare report writes them): a tank, a jet
  fs::copy_file(IMPACT_SOURCE_DIR "/scenes/dambreak-martin-moyce.toml", tank / "scene.toml");
  fs::copy_file(IMPACT_SOURCE_DIR "/scenes/long-fr2.86.toml", jet / "scene.toml");
  std::ofstream(tank / "dam_break.csv")
      << compare::columns::csv(compare::columns::dam_break,
                               {{"sph", "front_T", 3., 2.6, 2.51, 2.6 / 2.51 - 1., "ok"}});
  std::ofstream(d / "targets.toml") << "[long_term]\nrunup = 0.15\nh1 = 0.03\n";
  const auto results = compare::check(d / "targets.toml", {tank, jet});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_NE(results[0].what.find("jet"), std::string::npos) << results[0].what;
  compare::write_summary({tank, jet}, d / "report");
  std::ifstream f(d / "report" / "REPORT.md");
  const std::string report((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto section = report.find("## Against experiment\n");
  ASSERT_NE(section, std::string::npos) << report;
  EXPECT_NE(report.find("### tank\n", section), std::string::npos);
  EXPECT_EQ(report.find("### jet\n", section), std::string::npos);
  EXPECT_NE(report.find("| SPH | front_T | 3 | 2.6 | 2.51 | +3.6 % | ok |"), std::string::npos) << report;
  fs::remove_all(d);
}

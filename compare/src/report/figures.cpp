/// \file figures.cpp
/// \brief The figures' data files (the curves no CSV table holds) and the
///        parameters of the static scripts in compare/gnuplot/.
#include "impact/compare/solvers.hpp"
#include "impact/compare/figures.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "impact/compare/experiment.hpp"
#include "impact/compare/reference.hpp"

#ifndef IMPACT_GNUPLOT_DIR
#error "IMPACT_GNUPLOT_DIR (the folder of compare's gnuplot scripts) is set by compare/CMakeLists.txt"
#endif

namespace impact::compare {

namespace fs = std::filesystem;

namespace {

std::string g(double v) { return fmt::format("{:.8g}", v); }

/// A gnuplot string literal: single quotes, a quote doubled.
std::string literal(std::string_view s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

/// The array name[] of v's items (gnuplot has no empty array: none then).
template <class T, class F>
std::string array(std::string_view name, const std::vector<T>& v, F item) {
  if (v.empty()) return {};
  std::string o = fmt::format("array {}[{}] = [", name, v.size());
  for (std::size_t k = 0; k < v.size(); ++k) o += (k ? ", " : "") + item(v[k]);
  return o + "]\n";
}

}  // namespace

PlotArgs& PlotArgs::num(std::string_view name, double v) {
  s_ += fmt::format("{} = {}\n", name, std::isfinite(v) ? g(v) : std::string("NaN"));
  return *this;
}
PlotArgs& PlotArgs::flag(std::string_view name, bool v) {
  s_ += fmt::format("{} = {}\n", name, v ? 1 : 0);
  return *this;
}
PlotArgs& PlotArgs::text(std::string_view name, std::string_view v) {
  s_ += fmt::format("{} = {}\n", name, literal(v));
  return *this;
}
PlotArgs& PlotArgs::texts(std::string_view name, const std::vector<std::string>& v) {
  s_ += fmt::format("{}_n = {}\n", name, v.size()) + array(name, v, [](const std::string& x) { return literal(x); });
  return *this;
}
PlotArgs& PlotArgs::nums(std::string_view name, const std::vector<double>& v) {
  s_ += fmt::format("{}_n = {}\n", name, v.size()) + array(name, v, [](double x) { return g(x); });
  return *this;
}
PlotArgs& PlotArgs::lines(std::string_view prefix, const std::vector<Line>& c) {
  s_ += fmt::format("{}_n = {}\n", prefix, c.size());
  auto each = [&](const char* what, auto item) {
    s_ += array(fmt::format("{}_{}", prefix, what), c, item);
  };
  each("file", [](const Line& x) { return literal(x.file); });
  each("col", [](const Line& x) { return std::to_string(x.column); });
  each("lw", [](const Line& x) { return g(x.width); });
  each("dt", [](const Line& x) { return std::to_string(x.dash); });
  each("lc", [](const Line& x) { return literal(x.colour); });
  each("t", [](const Line& x) { return literal(x.title); });
  return *this;
}

fs::path gnuplot_script(std::string_view file) { return fs::path(IMPACT_GNUPLOT_DIR) / file; }

void plot(const fs::path& script, const fs::path& dir, const std::string& name, const PlotArgs& args) {
  if (!fs::is_regular_file(script)) throw std::runtime_error("gnuplot script " + script.string() + " not found");
  const std::string par = name + ".par", log = name + ".log";
  write_file(dir / par, "# cd " + dir.string() + " && gnuplot -c " + script.string() + " " + par + "\n" + args.str());
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot -c '" + script.string() + "' '" + par + "' > '" + log + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream f(dir / log);
    std::stringstream b;
    b << f.rdbuf();
    throw std::runtime_error("gnuplot failed on " + script.string() + " with " + (dir / par).string() + " (see " +
                             (dir / log).string() + "): " + b.str());
  }
}

const char* solver_colour(const std::string& solver) {
  return solver == "sph" ? "#1f77b4" : solver == "foam" ? "#d62728" : "#333333";
}

namespace {

/// The run's snapshot at time t (within half its sampling interval), or none.
const Snapshot* snapshot_at(const Record& r, double t) {
  const double tol = r.t.size() > 1 ? 0.5 * (r.t[1] - r.t[0]) : 1e-9;
  for (const Snapshot& s : r.snapshots)
    if (std::abs(s.t - t) <= tol) return &s;
  return nullptr;
}

/// A snapshot figure's panels (field.gp, flow.gp), one per run: its data
/// file, its title and half the run's particle spacing or cell.
struct Panels {
  std::vector<std::string> files, titles;
  std::vector<double> half;
  void add(const scene::Scene& s, const Record& r, const std::string& file, const std::string& title) {
    files.push_back(file);
    titles.push_back(title);
    half.push_back(0.5 * (r.solver == "sph" ? s.sph.d0 : s.foam.cell));
  }
  [[nodiscard]] bool empty() const noexcept { return files.empty(); }
  /// `a` with the panels' lists.
  PlotArgs& into(PlotArgs& a) const { return a.texts("panel_file", files).texts("panel_t", titles).nums("panel_half", half); }
};

/// Water only (SPH fluid particles, OpenFOAM cells with alpha >= 0.5) within
/// the plotted window; returns the highest and lowest pressure of the water.
std::pair<double, double> field_data(const Snapshot& s, double x0, const fs::path& file) {
  std::ostringstream o;
  o << "# x[m] y[m] p[MPa]\n";
  double pp = -1e300, lo = 1e300;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (s.type[i] != 0) continue;
    pp = std::max(pp, s.p[i]);
    lo = std::min(lo, s.p[i]);
    if (s.x[i] >= x0) o << g(s.x[i]) << " " << g(s.y[i]) << " " << g(s.p[i] / 1e6) << "\n";
  }
  write_file(file, o.str());
  return {pp, lo};
}

/// A curve as whitespace-separated columns x y [more...], NaN as "NaN".
std::string curve_data(const std::string& header, const Curve& c, const std::vector<const Curve*>& more = {}) {
  auto v = [](double x) { return std::isfinite(x) ? g(x) : std::string("NaN"); };
  std::ostringstream o;
  o << "# " << header << "\n";
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    o << v(c.x[i]) << " " << v(c.y[i]);
    for (const Curve* m : more) o << " " << v(m->y[i]);
    o << "\n";
  }
  return o.str();
}


using Line = PlotArgs::Line;

/// A dam break against its experiment: Martin & Moyce's front.png (Z against
/// T, with Koshizuka & Oka's and Ritter's) and residual_height.png, or
/// Lobovsky's sensors.png (the far-wall pressure at each sensor, sensor 2
/// with its 2.5-97.5 % band).
std::vector<fs::path> experiment_figures(const Inputs& in, const fs::path& fig) {
  const scene::Scene& s = in.scene;
  const ExperimentData& e = *in.experiment;
  const fs::path data = fig / "data";
  const std::string title = s.name + ": dam break, column " + g(s.geometry.water_length()) + " m x " + g(s.geometry.h0) + " m";
  std::vector<fs::path> out;
  if (e.name == scene::ExperimentName::martin_moyce) {
    write_file(data / "front_martin_moyce.dat", curve_data("T Z (Martin & Moyce 1952, Table 2)", e.front));
    write_file(data / "front_koshizuka_oka.dat", curve_data("T Z (Koshizuka & Oka 1996)", e.koshizuka));
    write_file(data / "residual_martin_moyce.dat", curve_data("tau H (Martin & Moyce 1952, Table 6)", e.residual));
    std::vector<Line> front, residual;
    for (const Record* r : in.runs()) {
      Curve c;
      for (const FrontPoint& p : front_arrivals(s, *r)) {
        c.x.push_back(p.T);
        c.y.push_back(p.Z);
      }
      write_file(data / ("front_" + r->solver + ".dat"), curve_data("T Z (the front passes the gauge)", c));
      const std::optional<Curve> h = residual_height(s, *r);
      write_file(data / ("residual_" + r->solver + ".dat"), curve_data("tau h/H (gauge nearest the back wall)", h ? *h : Curve{}));
      front.push_back({"data/front_" + r->solver + ".dat", 2, 2., 1, solver_colour(r->solver),
                       short_name(r->solver) + " (depth above " + g(100. * kFrontLevel) + " % of H)"});
      residual.push_back({"data/residual_" + r->solver + ".dat", 2, 2., 1, solver_colour(r->solver), short_name(r->solver)});
    }
    plot(gnuplot_script("front.gp"), fig, "front",
         PlotArgs().text("fig_title", title).num("z_max", s.geometry.L / s.geometry.water_length()).lines("curve", front));
    out.push_back(fig / "front.png");
    plot(gnuplot_script("residual_height.gp"), fig, "residual_height",
         PlotArgs().text("fig_title", title).lines("curve", residual));
    out.push_back(fig / "residual_height.png");
  }
  if (e.name == scene::ExperimentName::lobovsky) {
    std::vector<std::string> stems, titles, ids, colours, names;
    std::vector<double> band;
    for (const Sensor& sn : e.sensors) {
      const std::string stem = "sensor" + std::to_string(sn.number);
      const bool has_band = sn.low && sn.high;
      write_file(data / (stem + "_experiment.dat"),
                 has_band ? curve_data("t(g/H)^0.5 median 2.5% 97.5%", sn.p, {&*sn.low, &*sn.high})
                          : curve_data("t(g/H)^0.5 p/(rho g H) (digitised)", sn.p));
      for (const Record* r : in.runs()) {
        const std::optional<Curve> c = wall_pressure(s, *r, sn.y);
        write_file(data / (stem + "_" + r->solver + ".dat"), curve_data("t(g/H)^0.5 p/(rho g H)", c ? *c : Curve{}));
      }
      stems.push_back(stem);
      titles.push_back("sensor " + std::to_string(sn.number) + ", y = " + g(1e3 * sn.y) + " mm");
      band.push_back(has_band ? 1. : 0.);
    }
    for (const Record* r : in.runs()) {
      ids.push_back(r->solver);
      colours.push_back(solver_colour(r->solver));
      names.push_back(short_name(r->solver));
    }
    plot(gnuplot_script("sensors.gp"), fig, "sensors",
         PlotArgs()
             .text("fig_title", title)
             .num("t_max", s.run.end_time * std::sqrt(s.fluid.g / s.geometry.h0))
             .texts("sensor_stem", stems)
             .texts("sensor_t", titles)
             .nums("sensor_band", band)
             .texts("solver_id", ids)
             .texts("solver_lc", colours)
             .texts("solver_t", names));
    out.push_back(fig / "sensors.png");
  }
  return out;
}

/// The long term's figures: wall force, run-up and the gauge depth against
/// time, the SPH energy budget, and the flow (water speed) at each snapshot
/// time, the solvers side by side.
std::vector<fs::path> long_term_figures(const Inputs& in, const Tables& t, const fs::path& dir) {
  const scene::Scene& s = in.scene;
  const fs::path fig = dir / "figures", data = fig / "data";
  fs::create_directories(data);
  std::vector<fs::path> out;
  const bool tank = s.geometry.tank();
  const std::string title =
      tank ? s.name + ": dam break, column " + g(s.geometry.water_length()) + " m x " + g(s.geometry.h0) + " m"
           : s.name + ": Fr = " + g(std::round(100. * s.froude()) / 100.) + ", inflow " + g(s.geometry.h0) + " m at " +
                 g(s.geometry.v0) + " m/s";
  // The bore theory's lines (none for a tank's water column)
  const Bore b = tank ? Bore{} : reflected_bore(s.geometry.h0, s.geometry.v0, s.fluid.g, s.fluid.rho0);
  auto v = [](double x) { return std::isfinite(x) ? g(x) : std::string("NaN"); };
  for (const Record* r : in.runs()) {
    std::ostringstream d;
    d << "# t[s] wall force [kN/m], run-up [m], depth at the gauges [m], run-up two thick [m]\n";
    for (std::size_t i = 0; i < r->t.size(); ++i) {
      d << g(r->t[i]) << " " << v(r->wall_force[i] / 1e3) << " " << v(i < r->runup.size() ? r->runup[i] : NAN);
      for (const auto& gd : r->gauge_depth) d << " " << v(gd[i]);
      d << " " << v(i < r->runup_thick.size() ? r->runup_thick[i] : NAN) << "\n";
    }
    write_file(data / ("long_term_" + r->solver + ".dat"), d.str());
  }
  if (!in.runs().empty()) {
    // The depth panel: the bore theory's h1, or a tank's gauges where it has any.
    std::vector<Line> force, runup, depth;
    for (const Record* r : in.runs()) {
      const std::string file = "data/long_term_" + r->solver + ".dat", c = solver_colour(r->solver), n = short_name(r->solver);
      force.push_back({file, 2, 2., 1, c, n});
      runup.push_back({file, 3, 2., 1, c, n});
      if (!r->runup_thick.empty())
        runup.push_back({file, 4 + static_cast<int>(r->gauge_depth.size()), 1., 2, c, n + ", two thick"});
      for (std::size_t k = 0; k < r->gauge_depth.size() && k < 2; ++k)
        depth.push_back({file, 4 + static_cast<int>(k), k ? 1. : 2., k ? 3 : 1, c, n + ", x = " + g(r->gauge_x[k]) + " m"});
    }
    plot(gnuplot_script("long_term.gp"), fig, "long_term",
         PlotArgs()
             .text("fig_title", title)
             .num("t_end", s.run.end_time)
             .flag("depths", !tank || !depth.empty())
             .flag("bore", !tank)
             .num("bore_force", b.wall_force / 1e3)
             .num("bore_h1", b.h1)
             .lines("force", force)
             .lines("runup", runup)
             .lines("depth", depth));
    out.push_back(fig / "long_term.png");
  }
  if (const auto& E = t.energy) {
    plot(gnuplot_script("energy.gp"), fig, "energy",
         PlotArgs()
             .text("fig_title", title)
             .num("t_end", s.run.end_time)
             .flag("jump", E->jump_rate > 0.)
             .num("jump_rate", E->jump_rate / 1e3));
    out.push_back(fig / "energy.png");
  }
  // The flow at each snapshot time: water coloured by its speed.
  for (double st : s.run.snapshot_times) {
    Panels panels;
    double top = s.geometry.h0;
    for (const Record* r : in.runs()) {
      const Snapshot* sn = snapshot_at(*r, st);
      if (!sn || sn->u.size() != sn->x.size()) continue;
      std::ostringstream o;
      o << "# x[m] y[m] |v|[m/s]\n";
      for (std::size_t i = 0; i < sn->x.size(); ++i) {
        if (sn->type[i] != 0) continue;
        top = std::max(top, sn->y[i]);
        o << g(sn->x[i]) << " " << g(sn->y[i]) << " " << g(std::hypot(sn->u[i], sn->v[i])) << "\n";
      }
      const std::string file = "data/flow_" + r->solver + "_" + g(st) + ".dat";
      write_file(fig / file, o.str());
      panels.add(s, *r, file, short_name(r->solver) + ", CT " + g(std::round(r->ct_s)) + " s");
    }
    if (panels.empty()) continue;
    const std::string name = "flow_" + g(st);
    plot(gnuplot_script("flow.gp"), fig, name,
         panels.into(PlotArgs()
                         .text("png", name + ".png")
                         .text("fig_title", title + ": the flow at ST = " + g(st) + " s")
                         .num("L", s.geometry.L)
                         .num("ytop", std::min(s.geometry.height, 1.1 * top))
                         .num("cb_max", 2.5 * std::max(s.geometry.v0, std::sqrt(s.fluid.g * s.geometry.h0)))));
    out.push_back(fig / (name + ".png"));
  }
  if (in.experiment)
    for (const fs::path& p : experiment_figures(in, fig)) out.push_back(p);
  return out;
}

}  // namespace

std::vector<fs::path> write_figures(const Inputs& in, const Tables& t, const fs::path& dir) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw std::runtime_error("gnuplot not found on PATH (Debian package gnuplot-nox): cannot draw the figures");
  if (in.scene.regime() != scene::Regime::acoustic) return long_term_figures(in, t, dir);
  const scene::Scene& s = in.scene;
  const double pJ = s.p_J(), tA = s.acoustic_time();
  const fs::path fig = dir / "figures", data = fig / "data";
  fs::create_directories(data);
  std::vector<fs::path> out;
  const std::string title = s.name + ": c0 = " + g(s.fluid.c0) + " m/s, p_J = " + g(pJ / 1e6) + " MPa";
  double t_end = s.run.end_time;
  for (const Record* r : in.runs())
    if (!r->t.empty()) t_end = std::min(t_end, r->t.back());

  // Wall pressure at the bed probe and at mid-depth, from wall_pressure_<solver>.csv.
  std::size_t mid = 0;
  for (std::size_t k = 1; k < s.probes.heights.size(); ++k)
    if (std::abs(s.probes.heights[k] - 0.5 * s.geometry.h0) < std::abs(s.probes.heights[mid] - 0.5 * s.geometry.h0)) mid = k;
  {
    std::vector<Line> curves;
    std::vector<const Record*> series = in.runs();
    series.push_back(&in.acoustic);
    for (const Record* r : series) {
      const bool acoustic = r->solver == "acoustic";
      curves.push_back({"../wall_pressure_" + r->solver + ".csv", 0, acoustic ? 1.5 : 2., acoustic ? 2 : 1,
                        solver_colour(r->solver), short_name(r->solver)});
    }
    plot(gnuplot_script("wall_pressure.gp"), fig, "wall_pressure",
         PlotArgs()
             .text("fig_title", title)
             .num("pJ", pJ)
             .num("t_end_ms", 1e3 * t_end)
             .num("tA_ms", 1e3 * tA)
             .num("bed_col", 2)
             .num("mid_col", static_cast<double>(mid + 2))
             .text("bed_y", g(s.probes.heights[0]))
             .text("mid_y", g(s.probes.heights[mid]))
             .lines("curve", curves));
    out.push_back(fig / "wall_pressure.png");
  }

  // Field peak against p_J and the stopping shock of each solver's water, from series_<solver>.csv.
  if (!in.runs().empty()) {
    bool paper = false;
    for (const auto& r : t.very_short) paper = paper || r.solver == "paper-sph";
    std::vector<Line> curves;
    for (const Record* r : in.runs())
      curves.push_back({"../series_" + r->solver + ".csv", 2, 2., 1, solver_colour(r->solver), short_name(r->solver)});
    plot(gnuplot_script("field_peak.gp"), fig, "field_peak",
         PlotArgs()
             .text("fig_title", title)
             .num("pJ", pJ)
             .num("t_end_ms", 1e3 * t_end)
             .num("shock_tait", tait_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0, s.fluid.gamma).p / pJ)
             .num("shock_linear", linear_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0).p / pJ)
             .flag("paper", paper)
             .lines("curve", curves));
    out.push_back(fig / "field_peak.png");
  }

  // Short term (runs past 10 h0/c0): wall force and run-up against time.
  const auto& S = t.short_series;
  if (t_end > 10. * tA && !S.t.empty()) {
    std::ostringstream d;
    d << "# t[ms] wall force SPH, OpenFOAM [kN/m]; run-up SPH, OpenFOAM [m]; area at the floor SPH, OpenFOAM [m2/m]; "
         "run-up two thick SPH, OpenFOAM [m]\n";
    auto v = [](double x) { return std::isfinite(x) ? g(x) : std::string("NaN"); };
    const Record* sph = in.sph ? &*in.sph : nullptr;
    const Record* foam = in.foam ? &*in.foam : nullptr;
    for (std::size_t i = 0; i < S.t.size(); ++i) {
      auto force = [&](const Record* r) {
        return r && r->t.size() > 1 && S.t[i] <= r->t.back() ? at(r->t, r->wall_force, S.t[i]) / 1e3 : NAN;
      };
      d << g(1e3 * S.t[i]) << " " << v(force(sph)) << " " << v(force(foam)) << " " << v(S.sph_runup[i]) << " "
        << v(S.foam_runup[i]) << " " << v(S.sph_area[i]) << " " << v(S.foam_area[i]) << " " << v(S.sph_runup_thick[i])
        << " " << v(S.foam_runup_thick[i]) << "\n";
    }
    write_file(data / "short_term.dat", d.str());
    plot(gnuplot_script("short_term.gp"), fig, "short_term",
         PlotArgs()
             .text("fig_title", title)
             .num("t_end_ms", 1e3 * t_end)
             .text("colour_sph", solver_colour("sph"))
             .text("colour_foam", solver_colour("foam")));
    out.push_back(fig / "short_term.png");
  }

  // Pressure field at each snapshot time: SPH left, OpenFOAM right, one colour scale.
  const double x0 = std::max(0., s.geometry.L - 2.);
  for (double st : s.run.snapshot_times) {
    // the jet climbs the wall after the very short term
    const double ytop = st > 10. * tA ? s.geometry.height : s.geometry.h0 + 0.15;
    Panels panels;
    // One scale for both panels: from the lowest water pressure (tension
    // shown down to -p_J) to the highest, p_J at least.
    double hi = pJ, lo = -0.1 * pJ;
    for (const Record* r : in.runs()) {
      const Snapshot* sn = snapshot_at(*r, st);
      if (!sn) continue;
      const std::string file = "data/field_" + r->solver + "_" + g(st) + ".dat";
      const auto [pp, low] = field_data(*sn, x0, fig / file);
      hi = std::max(hi, pp);
      lo = std::min(lo, std::max(low, -pJ));
      panels.add(s, *r, file,
                 short_name(r->solver) + ", p_p = " + g(std::round(pp / 1e4) / 1e2) + " MPa (" +
                     g(std::round(1e3 * pp / pJ) / 10.) + " % of p_J), lowest " + g(std::round(low / 1e4) / 1e2 + 0.) +
                     " MPa, CT " + g(std::round(r->ct_s)) + " s");
    }
    if (panels.empty()) continue;
    const std::string name = "field_" + g(st);
    plot(gnuplot_script("field.gp"), fig, name,
         panels.into(PlotArgs()
                         .text("png", name + ".png")
                         .text("fig_title", title + ": pressure field at ST = " + g(st) + " s")
                         .num("x0", x0)
                         .num("L", s.geometry.L)
                         .num("ytop", ytop)
                         .num("cb_lo", lo / 1e6)
                         .num("cb_hi", hi / 1e6)));
    out.push_back(fig / (name + ".png"));
  }
  return out;
}

}  // namespace impact::compare

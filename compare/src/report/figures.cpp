/// \file figures.cpp
#include "impact/compare/solvers.hpp"
#include "impact/compare/figures.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "impact/compare/experiment.hpp"
#include "impact/compare/reference.hpp"

namespace impact::compare {

namespace fs = std::filesystem;

namespace {

std::string g(double v) { return fmt::format("{:.8g}", v); }

/// t [ms] and the probe pressures over p_J, whitespace separated, NaN as "NaN".
std::string probe_data(const Record& r, double pJ) {
  std::ostringstream o;
  o << "# t[ms]";
  for (double y : r.heights) o << " p/pJ(y=" << g(y) << ")";
  o << "\n";
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    o << g(1e3 * r.t[i]);
    for (const auto& p : r.probe) o << " " << (std::isfinite(p[i]) ? g(p[i] / pJ) : "NaN");
    o << "\n";
  }
  return o.str();
}

std::string peak_data(const Record& r, double pJ) {
  std::ostringstream o;
  o << "# t[ms] p_max/pJ x[m] y[m]\n";
  for (std::size_t i = 0; i < r.t.size(); ++i)
    o << g(1e3 * r.t[i]) << " " << g(r.p_max[i] / pJ) << " " << g(r.p_max_x[i]) << " " << g(r.p_max_y[i]) << "\n";
  return o.str();
}

const Snapshot* snapshot_at(const Record& r, double t, double tol) {
  for (const Snapshot& s : r.snapshots)
    if (std::abs(s.t - t) <= tol) return &s;
  return nullptr;
}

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


}  // namespace

void run_gnuplot(const fs::path& script) {
  const fs::path log = fs::path(script).replace_extension(".log");
  const std::string cmd = "cd '" + script.parent_path().string() + "' && gnuplot '" +
                          script.filename().string() + "' > '" + log.filename().string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::ifstream f(log);
    std::stringstream b;
    b << f.rdbuf();
    throw std::runtime_error("gnuplot failed on " + script.string() + " (see " + log.string() + "): " + b.str());
  }
}

const char* solver_colour(const std::string& solver) {
  return solver == "sph" ? "#1f77b4" : solver == "foam" ? "#d62728" : "#333333";
}

namespace {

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

/// A dam break against its experiment: Martin & Moyce's front.png (Z against
/// T, with Koshizuka & Oka's and Ritter's) and residual_height.png, or
/// Lobovsky's sensors.png (the far-wall pressure at each sensor, sensor 2
/// with its 2.5-97.5 % band).
std::vector<fs::path> experiment_figures(const Inputs& in, const fs::path& fig) {
  const scene::Scene& s = in.scene;
  const ExperimentData& e = *in.experiment;
  const fs::path data = fig / "data";
  const std::string head = "set terminal pngcairo size 1200,800 font 'Sans,11'\n";
  const std::string title = s.name + ": dam break, column " + g(s.geometry.water_length()) + " m x " + g(s.geometry.h0) + " m";
  std::vector<fs::path> out;
  if (e.name == scene::ExperimentName::martin_moyce) {
    write_file(data / "front_martin_moyce.dat", curve_data("T Z (Martin & Moyce 1952, Table 2)", e.front));
    write_file(data / "front_koshizuka_oka.dat", curve_data("T Z (Koshizuka & Oka 1996)", e.koshizuka));
    write_file(data / "residual_martin_moyce.dat", curve_data("tau H (Martin & Moyce 1952, Table 6)", e.residual));
    for (const Record* r : in.runs()) {
      Curve c;
      for (const FrontPoint& p : front_arrivals(s, *r)) {
        c.x.push_back(p.T);
        c.y.push_back(p.Z);
      }
      write_file(data / ("front_" + r->solver + ".dat"), curve_data("T Z (the front passes the gauge)", c));
      const std::optional<Curve> h = residual_height(s, *r);
      write_file(data / ("residual_" + r->solver + ".dat"), curve_data("tau h/H (gauge nearest the back wall)", h ? *h : Curve{}));
    }
    std::ostringstream gp;
    gp << head << "set output 'front.png'\nset title '" << title << ": the surge front'\nset grid\nset key top left\n"
       << "set datafile missing 'NaN'\nset xlabel 'T = t (g H)^{1/2} / a'\nset ylabel 'Z = x / a'\nset xrange [0:*]\nset yrange [1:"
       << g(s.geometry.L / s.geometry.water_length()) << "]\n"
       << "plot 1 + 2 * x w l dt 2 lc rgb '#888888' t 'Ritter (shallow water)', "
       << "'data/front_martin_moyce.dat' u 1:2 w p pt 5 ps 1.3 lc rgb '#000000' t 'Martin and Moyce (1952)', "
       << "'data/front_koshizuka_oka.dat' u 1:2 w p pt 6 ps 1.3 lc rgb '#2ca02c' t 'Koshizuka and Oka (1996)'";
    for (const Record* r : in.runs())
      gp << ", 'data/front_" << r->solver << ".dat' u 1:2 w lp lw 2 pt 7 ps 0.8 lc rgb '" << solver_colour(r->solver)
         << "' t '" << short_name(r->solver) << " (depth above " << g(100. * kFrontLevel) << " % of H)'";
    gp << "\n";
    write_file(fig / "front.gp", gp.str());
    run_gnuplot(fig / "front.gp");
    out.push_back(fig / "front.png");
    std::ostringstream rh;
    rh << head << "set output 'residual_height.png'\nset title '" << title
       << ": the height of the column at the back wall'\nset grid\nset key top right\nset datafile missing 'NaN'\n"
       << "set xlabel 'tau = t (g / a)^{1/2}'\nset ylabel 'h / H'\nset xrange [0:*]\nset yrange [0:1.1]\nplot "
       << "'data/residual_martin_moyce.dat' u 1:2 w p pt 5 ps 1.3 lc rgb '#000000' t 'Martin and Moyce (1952)'";
    for (const Record* r : in.runs())
      rh << ", 'data/residual_" << r->solver << ".dat' u 1:2 w l lw 2 lc rgb '" << solver_colour(r->solver) << "' t '"
         << short_name(r->solver) << "'";
    rh << "\n";
    write_file(fig / "residual_height.gp", rh.str());
    run_gnuplot(fig / "residual_height.gp");
    out.push_back(fig / "residual_height.png");
  }
  if (e.name == scene::ExperimentName::lobovsky) {
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1400,1000 font 'Sans,11'\nset output 'sensors.png'\n"
       << "set multiplot layout 2,2 title '" << title << ": pressure on the far wall'\nset grid\nset key top right\n"
       << "set datafile missing 'NaN'\nset xlabel 't (g / H)^{1/2}'\nset ylabel 'p / (rho g H)'\nset xrange [0:"
       << g(s.run.end_time * std::sqrt(s.fluid.g / s.geometry.h0)) << "]\nset yrange [-0.2:*]\n";
    for (const Sensor& sn : e.sensors) {
      const std::string stem = "sensor" + std::to_string(sn.number);
      const bool band = sn.low && sn.high;
      write_file(data / (stem + "_experiment.dat"),
                 band ? curve_data("t(g/H)^0.5 median 2.5% 97.5%", sn.p, {&*sn.low, &*sn.high})
                      : curve_data("t(g/H)^0.5 p/(rho g H) (digitised)", sn.p));
      for (const Record* r : in.runs()) {
        const std::optional<Curve> c = wall_pressure(s, *r, sn.y);
        write_file(data / (stem + "_" + r->solver + ".dat"), curve_data("t(g/H)^0.5 p/(rho g H)", c ? *c : Curve{}));
      }
      gp << "set title 'sensor " << sn.number << ", y = " << g(1e3 * sn.y) << " mm'\nplot ";
      if (band)
        gp << "'data/" << stem << "_experiment.dat' u 1:3:4 w filledcurves fc rgb '#bbbbbb' fs solid 0.6 noborder "
           << "t 'experiment, 2.5-97.5 %', '' u 1:2 w l lw 1.5 lc rgb '#000000' t 'experiment, median'";
      else
        gp << "'data/" << stem << "_experiment.dat' u 1:2 w lp lw 1.5 pt 7 ps 0.5 lc rgb '#000000' t 'experiment (digitised)'";
      for (const Record* r : in.runs())
        gp << ", 'data/" << stem << "_" << r->solver << ".dat' u 1:2 w l lw 1.5 lc rgb '" << solver_colour(r->solver)
           << "' t '" << short_name(r->solver) << "'";
      gp << "\n";
    }
    gp << "unset multiplot\n";
    write_file(fig / "sensors.gp", gp.str());
    run_gnuplot(fig / "sensors.gp");
    out.push_back(fig / "sensors.png");
  }
  return out;
}

}  // namespace

/// The long term's figures: wall force, run-up and the gauge depth against
/// time, the SPH energy budget, and the flow (water speed) at each snapshot
/// time, the solvers side by side.
std::vector<fs::path> long_term_figures(const Inputs& in, const Tables& t, const fs::path& dir) {
  const scene::Scene& s = in.scene;
  const fs::path fig = dir / "figures", data = fig / "data";
  fs::create_directories(data);
  std::vector<fs::path> out;
  const std::string head = "set terminal pngcairo size 1200,900 font 'Sans,11'\n";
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
    bool depths = !tank;
    for (const Record* r : in.runs()) depths = depths || !r->gauge_depth.empty();
    std::ostringstream gp;
    gp << head << "set output 'long_term.png'\nset multiplot layout " << (depths ? 3 : 2) << ",1 title '" << title << "'\n"
       << "set grid\nset xrange [0:" << g(s.run.end_time) << "]\nset key top left\nset datafile missing 'NaN'\n"
       << "set ylabel 'wall force [kN/m]'\nplot ";
    if (!tank) gp << g(b.wall_force / 1e3) << " w l dt 2 lc rgb '#000000' t 'rho_0 g h_1^2/2 (bore theory)', ";
    for (std::size_t k = 0; k < in.runs().size(); ++k) {
      const Record* r = in.runs()[k];
      gp << (k ? ", " : "") << "'data/long_term_" << r->solver << ".dat' u 1:2 w l lw 2 lc rgb '" << solver_colour(r->solver)
         << "' t '" << short_name(r->solver) << "'";
    }
    gp << "\nset ylabel 'run-up on the wall [m]'\n" << (depths ? "" : "set xlabel 't [s]'\n") << "plot ";
    for (std::size_t k = 0; k < in.runs().size(); ++k) {
      const Record* r = in.runs()[k];
      gp << (k ? ", " : "") << "'data/long_term_" << r->solver << ".dat' u 1:3 w l lw 2 lc rgb '" << solver_colour(r->solver)
         << "' t '" << short_name(r->solver) << "'";
      if (!r->runup_thick.empty())
        gp << ", 'data/long_term_" << r->solver << ".dat' u 1:" << 4 + r->gauge_depth.size() << " w l lw 1 dt 2 lc rgb '"
           << solver_colour(r->solver) << "' t '" << short_name(r->solver) << ", two thick'";
    }
    if (depths) {
      gp << "\nset xlabel 't [s]'\nset ylabel 'water depth [m]'\nplot ";
      if (!tank) gp << g(b.h1) << " w l dt 2 lc rgb '#000000' t 'h_1 (bore theory)'";
      bool first = tank;
      for (const Record* r : in.runs())
        for (std::size_t k = 0; k < r->gauge_depth.size() && k < 2; ++k, first = false)
          gp << (first ? "" : ", ") << "'data/long_term_" << r->solver << ".dat' u 1:" << 4 + k << " w l lw " << (k ? "1 dt 3" : "2")
             << " lc rgb '" << solver_colour(r->solver) << "' t '" << short_name(r->solver) << ", x = " << g(r->gauge_x[k]) << " m'";
    }
    gp << "\nunset multiplot\n";
    write_file(fig / "long_term.gp", gp.str());
    run_gnuplot(fig / "long_term.gp");
    out.push_back(fig / "long_term.png");
  }
  if (const auto& E = t.energy) {
    std::ostringstream d;
    d << "# t[s] E = kinetic + potential + elastic, inflow, removed, dissipated [kJ/m]\n";
    for (std::size_t i = 0; i < E->t.size(); ++i)
      d << g(E->t[i]) << " " << g((E->kinetic[i] + E->potential[i] + E->elastic[i]) / 1e3) << " " << g(E->inflow[i] / 1e3)
        << " " << g(E->removed[i] / 1e3) << " " << g(E->dissipated[i] / 1e3) << "\n";
    write_file(data / "energy.dat", d.str());
    std::ostringstream gp;
    gp << head << "set output 'energy.png'\nset multiplot layout 2,1 title '" << title << ": SPH energy budget'\n"
       << "set grid\nset xrange [0:" << g(s.run.end_time) << "]\nset key top left\nset ylabel 'energy [kJ/m]'\n"
       << "plot 'data/energy.dat' u 1:($2-$2[0]) w l lw 2 t 'E(t) - E(0)', '' u 1:3 w l lw 2 t 'brought in by the inflow', "
          "'' u 1:4 w l lw 2 t 'taken out'\n"
       << "set xlabel 't [s]'\nset ylabel 'dissipated [kJ/m]'\nplot 'data/energy.dat' u 1:5 w l lw 2 t 'E(0) + in - out - E(t)'";
    if (E->jump_rate > 0.) gp << ", " << g(E->jump_rate / 1e3) << " * x w l dt 2 lc rgb '#000000' t 'the bore theory''s loss (from t = 0)'";
    gp << "\nunset multiplot\n";
    // gnuplot has no $2[0]: the first value is written into the script instead
    std::string script = gp.str();
    const std::string first = g((E->kinetic[0] + E->potential[0] + E->elastic[0]) / 1e3);
    for (std::size_t p; (p = script.find("$2[0]")) != std::string::npos;) script.replace(p, 5, first);
    write_file(fig / "energy.gp", script);
    run_gnuplot(fig / "energy.gp");
    out.push_back(fig / "energy.png");
  }
  // The flow at each snapshot time: water coloured by its speed.
  for (double st : s.run.snapshot_times) {
    struct Panel { const Record* r; double d; };
    std::vector<Panel> panels;
    double top = s.geometry.h0;
    for (const Record* r : in.runs()) {
      const double tol = r->t.size() > 1 ? 0.5 * (r->t[1] - r->t[0]) : 1e-9;
      const Snapshot* sn = snapshot_at(*r, st, tol);
      if (!sn || sn->u.size() != sn->x.size()) continue;
      std::ostringstream o;
      o << "# x[m] y[m] |v|[m/s]\n";
      for (std::size_t i = 0; i < sn->x.size(); ++i) {
        if (sn->type[i] != 0) continue;
        top = std::max(top, sn->y[i]);
        o << g(sn->x[i]) << " " << g(sn->y[i]) << " " << g(std::hypot(sn->u[i], sn->v[i])) << "\n";
      }
      write_file(data / ("flow_" + r->solver + "_" + g(st) + ".dat"), o.str());
      panels.push_back({r, r->solver == "sph" ? s.sph.d0 : s.foam.cell});
    }
    if (panels.empty()) continue;
    const double ytop = std::min(s.geometry.height, 1.1 * top);
    const std::string png = "flow_" + g(st) + ".png";
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1400," << 420 * panels.size() << " font 'Sans,11'\nset output '" << png << "'\n"
       << "set multiplot layout " << panels.size() << ",1 title '" << title << ": the flow at ST = " << g(st) << " s'\n"
       << "set xrange [0:" << g(s.geometry.L) << "]\nset yrange [0:" << g(ytop) << "]\n"
       << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\nset cblabel '|v| [m/s]'\n"
       << "set cbrange [0:" << g(2.5 * std::max(s.geometry.v0, std::sqrt(s.fluid.g * s.geometry.h0))) << "]\n"
       << "set palette rgb 33,13,10\nset style fill solid noborder\n";
    for (const auto& p : panels)
      gp << "set title '" << short_name(p.r->solver) << ", CT " << g(std::round(p.r->ct_s)) << " s'\n"
         << "plot 'data/flow_" << p.r->solver << "_" << g(st) << ".dat' u 1:2:(" << g(0.5 * p.d) << "):(" << g(0.5 * p.d)
         << "):3 w boxxy lc palette notitle\n";
    gp << "unset multiplot\n";
    const fs::path script = fig / ("flow_" + g(st) + ".gp");
    write_file(script, gp.str());
    run_gnuplot(script);
    out.push_back(fig / png);
  }
  if (in.experiment)
    for (const fs::path& p : experiment_figures(in, fig)) out.push_back(p);
  return out;
}


std::vector<fs::path> write_figures(const Inputs& in, const Tables& t, const fs::path& dir) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw std::runtime_error("gnuplot not found on PATH (Debian package gnuplot-nox): cannot draw the figures");
  if (in.scene.regime() != scene::Regime::acoustic) return long_term_figures(in, t, dir);
  const scene::Scene& s = in.scene;
  const double pJ = s.p_J(), tA = s.acoustic_time();
  const fs::path fig = dir / "figures", data = fig / "data";
  fs::create_directories(data);
  std::vector<fs::path> out;
  std::vector<const Record*> series = in.runs();
  series.push_back(&in.acoustic);
  for (const Record* r : series) write_file(data / ("wall_pressure_" + r->solver + ".dat"), probe_data(*r, pJ));
  for (const Record* r : in.runs()) write_file(data / ("field_peak_" + r->solver + ".dat"), peak_data(*r, pJ));

  const std::string head = "set terminal pngcairo size 1200,800 font 'Sans,11'\n";
  const std::string title = s.name + ": c0 = " + g(s.fluid.c0) + " m/s, p_J = " + g(pJ / 1e6) + " MPa";
  double t_end = s.run.end_time;
  for (const Record* r : in.runs())
    if (!r->t.empty()) t_end = std::min(t_end, r->t.back());

  // Wall pressure at the bed probe and at mid-depth.
  std::size_t mid = 0;
  for (std::size_t k = 1; k < s.probes.heights.size(); ++k)
    if (std::abs(s.probes.heights[k] - 0.5 * s.geometry.h0) < std::abs(s.probes.heights[mid] - 0.5 * s.geometry.h0)) mid = k;
  {
    std::ostringstream gp;
    gp << head << "set output 'wall_pressure.png'\nset multiplot layout 2,1 title '" << title << "'\n"
       << "set grid\nset xrange [0:" << g(1e3 * t_end) << "]\nset ylabel 'p / p_J'\nset key top right\n"
       << "set arrow 1 from " << g(1e3 * tA) << ", graph 0 to " << g(1e3 * tA) << ", graph 1 nohead dt 2 lc rgb '#888888'\n";
    for (std::size_t k : {std::size_t{0}, mid}) {
      gp << "set title 'wall pressure at y = " << g(s.probes.heights[k]) << " m" << (k == 0 ? " (bed probe)" : " (mid-depth)")
         << "; dashed: t = h0/c0'\n";
      if (k == mid) gp << "set xlabel 't [ms]'\n";
      gp << "plot ";
      for (std::size_t j = 0; j < series.size(); ++j)
        gp << (j ? ", " : "") << "'data/wall_pressure_" << series[j]->solver << ".dat' u 1:" << k + 2
           << " w l lw " << (series[j]->solver == "acoustic" ? "1.5 dt 2" : "2") << " lc rgb '" << solver_colour(series[j]->solver)
           << "' t '" << short_name(series[j]->solver) << "'";
      gp << "\n";
    }
    gp << "unset multiplot\n";
    write_file(fig / "wall_pressure.gp", gp.str());
    run_gnuplot(fig / "wall_pressure.gp");
    out.push_back(fig / "wall_pressure.png");
  }

  // Field peak against p_J and the stopping shock of each solver's water.
  if (!in.runs().empty()) {
    const auto shock = tait_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0, s.fluid.gamma);
    std::ostringstream paper;
    paper << "# t[ms] paper SPH p_p/pJ, paper Flow3D p_p/pJ\n";
    bool any_paper = false;
    for (const auto& r : t.very_short)
      if (r.solver == "paper-sph") {
        for (const auto& q : t.very_short)
          if (q.solver == "paper-flow3d" && q.st == r.st) {
            paper << g(1e3 * r.st) << " " << g(r.peak_pa / pJ) << " " << g(q.peak_pa / pJ) << "\n";
            any_paper = true;
          }
      }
    write_file(data / "field_peak_paper.dat", paper.str());
    std::ostringstream gp;
    gp << head << "set output 'field_peak.png'\nset title '" << title
       << ": peak of the pressure field'\nset grid\nset xlabel 't [ms]'\nset ylabel 'p_{max} / p_J'\n"
       << "set xrange [0:" << g(1e3 * t_end) << "]\nset yrange [0:1.4]\nset key bottom left\n"
       << "plot 1 w l lw 1.5 lc rgb '#000000' t 'p_J', " << g(shock.p / pJ)
       << " w l dt 2 lc rgb '#1f77b4' t 'stopping shock, Tait (SPH water)', "
       << g(linear_stopping_shock(s.fluid.rho0, s.fluid.c0, s.geometry.v0).p / pJ)
       << " w l dt 3 lc rgb '#d62728' t 'stopping shock, linear EOS (OpenFOAM water)'";
    for (const Record* r : in.runs())
      gp << ", 'data/field_peak_" << r->solver << ".dat' u 1:2 w l lw 2 lc rgb '" << solver_colour(r->solver) << "' t '" << short_name(r->solver) << "'";
    if (any_paper)
      gp << ", 'data/field_peak_paper.dat' u 1:2 w p pt 7 ps 1.5 lc rgb '#1f77b4' t 'SPH (paper)'"
         << ", 'data/field_peak_paper.dat' u 1:3 w p pt 5 ps 1.5 lc rgb '#d62728' t 'Flow3D (paper)'";
    gp << "\n";
    write_file(fig / "field_peak.gp", gp.str());
    run_gnuplot(fig / "field_peak.gp");
    out.push_back(fig / "field_peak.png");
  }

  // Pressure field at each snapshot time: SPH left, OpenFOAM right, one colour scale.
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
    std::ostringstream gp;
    gp << head << "set output 'short_term.png'\nset multiplot layout 3,1 title '" << title << ": short term'\n"
       << "set grid\nset xrange [0:" << g(1e3 * t_end) << "]\nset key top right\nset datafile missing 'NaN'\n"
       << "set ylabel 'wall force [kN/m]'\nplot 'data/short_term.dat' u 1:2 w l lw 2 lc rgb '" << solver_colour("sph")
       << "' t 'SPH', '' u 1:3 w l lw 2 lc rgb '" << solver_colour("foam") << "' t 'OpenFOAM'\n"
       << "set ylabel 'run-up on the wall [m]'\nplot 'data/short_term.dat' u 1:4 w l lw 2 lc rgb '" << solver_colour("sph")
       << "' t 'SPH', '' u 1:5 w l lw 2 lc rgb '" << solver_colour("foam") << "' t 'OpenFOAM', '' u 1:8 w l lw 1 dt 2 lc rgb '"
       << solver_colour("sph") << "' t 'SPH, two thick', '' u 1:9 w l lw 1 dt 2 lc rgb '" << solver_colour("foam")
       << "' t 'OpenFOAM, two thick'\n"
       << "set xlabel 't [ms]'\nset ylabel 'water at the floor [m2/m]'\nplot 'data/short_term.dat' u 1:6 w l lw 2 lc rgb '"
       << solver_colour("sph") << "' t 'SPH', '' u 1:7 w l lw 2 lc rgb '" << solver_colour("foam") << "' t 'OpenFOAM'\n"
       << "unset multiplot\n";
    write_file(fig / "short_term.gp", gp.str());
    run_gnuplot(fig / "short_term.gp");
    out.push_back(fig / "short_term.png");
  }

  const double x0 = std::max(0., s.geometry.L - 2.);
  for (double st : s.run.snapshot_times) {
    // the jet climbs the wall after the very short term
    const double ytop = st > 10. * tA ? s.geometry.height : s.geometry.h0 + 0.15;
    struct Panel { const Record* r; const Snapshot* sn; double pp, lo, d; };
    std::vector<Panel> panels;
    for (const Record* r : in.runs()) {
      const double tol = r->t.size() > 1 ? 0.5 * (r->t[1] - r->t[0]) : 1e-9;
      const Snapshot* sn = snapshot_at(*r, st, tol);
      if (!sn) continue;
      const double d = r->solver == "sph" ? s.sph.d0 : s.foam.cell;
      const auto [pp, lo] = field_data(*sn, x0, data / ("field_" + r->solver + "_" + g(st) + ".dat"));
      panels.push_back({r, sn, pp, lo, d});
    }
    if (panels.empty()) continue;
    // One scale for both panels: from the lowest water pressure (tension
    // shown down to -p_J) to the highest, p_J at least.
    double hi = pJ, lo = -0.1 * pJ;
    for (const auto& p : panels) {
      hi = std::max(hi, p.pp);
      lo = std::min(lo, std::max(p.lo, -pJ));
    }
    const std::string png = "field_" + g(st) + ".png";
    std::ostringstream gp;
    gp << "set terminal pngcairo size " << 900 * panels.size() << ",400 font 'Sans,11'\nset output '" << png << "'\n"
       << "set multiplot layout 1," << panels.size() << " title '" << title << ": pressure field at ST = " << g(st) << " s'\n"
       << "set xrange [" << g(x0) << ":" << g(s.geometry.L) << "]\nset yrange [0:" << g(ytop) << "]\n"
       << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\nset cblabel 'p [MPa]'\n"
       << "set cbrange [" << g(lo / 1e6) << ":" << g(hi / 1e6) << "]\n"
       // diverging palette with white at p = 0
       << "set palette defined (" << g(lo / 1e6) << " '#313695', " << g(0.5 * lo / 1e6) << " '#74add1', 0 '#f7f7f7', "
       << g(0.35 * hi / 1e6) << " '#fee090', " << g(0.7 * hi / 1e6) << " '#f46d43', " << g(hi / 1e6) << " '#a50026')\n"
       << "set style fill solid noborder\n"
       << "set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb '#c8c8c8' fs solid noborder\n";
    for (const auto& p : panels) {
      gp << "set title '" << short_name(p.r->solver) << ", p_p = " << g(std::round(p.pp / 1e4) / 1e2) << " MPa ("
         << g(std::round(1e3 * p.pp / pJ) / 10.) << " % of p_J), lowest " << g(std::round(p.lo / 1e4) / 1e2 + 0.)
         << " MPa, CT " << g(std::round(p.r->ct_s)) << " s'\n"
         << "plot 'data/field_" << p.r->solver << "_" << g(st) << ".dat' u 1:2:(" << g(0.5 * p.d) << "):("
         << g(0.5 * p.d) << "):3 w boxxy lc palette notitle\n";
    }
    gp << "unset multiplot\n";
    const fs::path script = fig / ("field_" + g(st) + ".gp");
    write_file(script, gp.str());
    run_gnuplot(script);
    out.push_back(fig / png);
  }
  return out;
}

}  // namespace impact::compare

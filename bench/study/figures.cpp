/// \file figures.cpp
/// \brief The study's figures (gnuplot) and study.md.
#include "study.hpp"

namespace impact::study {

// ------------------------------------------------------------------ figures

namespace {
/// The study's static gnuplot scripts (bench/study/gnuplot/).
fs::path script(const char* file) { return fs::path(IMPACT_SOURCE_DIR) / "bench" / "study" / "gnuplot" / file; }
}  // namespace

void figures(const Plan& p, const std::vector<Measured>& M, const fs::path& out) {
  const fs::path data = out / "data";
  fs::create_directories(data);
  std::vector<std::string> panels, solvers;  // each panel's solvers, e.g. "sph foam"
  for (const auto& name : kMetrics) {
    std::string any;
    for (const char* solver : {"sph", "foam"}) {
      const auto v = points(p, M, solver, name);
      if (v.empty()) continue;
      any += (any.empty() ? "" : " ") + std::string(solver);
      std::ostringstream a, f;
      for (const auto& x : v) a << x.ct << " " << std::max(x.err, 1e-5) << "\n";
      for (const auto& x : front(v)) f << x.ct << " " << std::max(x.err, 1e-5) << "\n";
      impact::compare::write_file(data / ("pareto_" + name + "_" + solver + ".dat"), a.str());
      impact::compare::write_file(data / ("front_" + name + "_" + solver + ".dat"), f.str());
    }
    if (!any.empty()) {
      panels.push_back(name);
      solvers.push_back(any);
    }
  }
  const int cols = 3, rows = std::max<int>(1, (static_cast<int>(panels.size()) + cols - 1) / cols);
  if (!panels.empty())
    impact::compare::plot(script("pareto.gp"), out, "pareto",
                          impact::compare::PlotArgs()
                              .num("rows", rows)
                              .num("cols", cols)
                              .texts("panel", panels)
                              .texts("panel_solvers", solvers)
                              .text("colour_sph", impact::compare::solver_colour("sph"))
                              .text("colour_foam", impact::compare::solver_colour("foam")));

  // The stability map: one row per group, one column per value, coloured by outcome.
  std::ostringstream d;
  int row = 0, columns = 1;
  std::vector<std::string> names;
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
    names.push_back(G.name);
    ++row;
  }
  impact::compare::write_file(data / "stability.dat", d.str());
  if (row > 0)
    impact::compare::plot(script("stability.gp"), out, "stability",
                          impact::compare::PlotArgs().num("columns", columns).texts("group", names));
}

// ------------------------------------------------------------------ study.md

std::string pct(double e) { return str("{:.2f} %", 100. * e); }

void study_md(const Plan& p, const std::vector<Measured>& M, std::ostringstream& conv, std::ostringstream& cost,
              const fs::path& out, double planned_s, double spent_s, const std::string& sharing) {
  std::ostringstream o;
  o << "# The speed/accuracy study\n\n";
  int counts[6] = {0, 0, 0, 0, 0, 0};
  for (const auto& m : M) {
    const auto& s = m.outcome.state;
    ++counts[s == "ok" ? 0 : s == "failed" ? 1 : s == "refused" ? 2 : s == "hung" ? 3 : s == "skipped" ? 4 : 5];
  }
  o << p.runs.size() << " runs planned, those to make estimated at " << str("{:.0f}", planned_s)
    << " s on the cores against a budget of "
    << str("{:.0f}", p.budget_s) << " s; this call's runs took " << str("{:.0f}", spent_s) << " s (runs kept from "
    << "an earlier call cost nothing). Outcomes: " << counts[0] << " ok, " << counts[1] << " failed on a check, "
    << counts[2] << " refused by the scene, " << counts[3] << " hung, " << counts[4] << " skipped (over budget), "
    << counts[5] << " not run. CT is the wall-clock time of each solver command (its mesh and set-up included), "
    << sharing << ".\n\n";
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
        else o << " " << p.runs[it->run].group << ": " << p.runs[it->run].label << " (" << str("{:.1f}", it->ct) << " s, "
               << pct(it->err) << ") |";
      }
      const auto best = std::min_element(v.begin(), v.end(), [](const Point& a, const Point& b) { return a.err < b.err; });
      o << " " << p.runs[best->run].group << ": " << p.runs[best->run].label << " (" << str("{:.1f}", best->ct) << " s, "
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
    o << "| " << r.group << ": " << r.label << " | " << str("{:.0f}", n) << " | " << str("{:.1f}", M[k].outcome.ct_s)
      << " | " << pct(*pl) << " | " << pct(*re) << " | " << (meets ? "yes" : "no") << " |\n";
  }
  o << "\n" << (cheapest ? "Cheapest that meets it: " + p.runs[*cheapest].group + ": " + p.runs[*cheapest].label + " (" +
                               str("{:.1f}", M[*cheapest].outcome.ct_s) + " s)."
                         : std::string("No run meets it."))
    << "\n";
  impact::compare::write_file(out / "study.md", o.str());
}


}  // namespace impact::study

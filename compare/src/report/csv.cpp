/// \file csv.cpp
/// \brief The tables' CSV files of a results folder, each written whole
///        (a .part file renamed).
#include "impact/compare/solvers.hpp"
#include "impact/compare/tables.hpp"
#include "impact/scene/format.hpp"
#include "markdown.hpp"
#include "text.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "impact/compare/paper.hpp"
#include "impact/compare/reference.hpp"

namespace impact::compare {

using namespace text;

void write_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".part";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
    f << text;
    f.close();
    if (!f) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

namespace {
/// runup.csv: both solvers' run-up, highest wet point and two thick, on one time grid.
void write_runup_csv(const ShortTermSeries& S, const std::filesystem::path& dir) {
  std::ostringstream rc;
  rc << "t,sph_m,foam_m,sph_thick_m,foam_thick_m\n";
  for (std::size_t i = 0; i < S.t.size(); ++i)
    rc << num(S.t[i]) << "," << num(S.sph_runup[i]) << "," << num(S.foam_runup[i]) << "," << num(S.sph_runup_thick[i])
       << "," << num(S.foam_runup_thick[i]) << "\n";
  write_file(dir / "runup.csv", rc.str());
}

std::string wall_pressure_csv(const Record& r) {
  std::ostringstream o;
  o << "t";
  for (double y : r.heights) o << ",y=" << num(y);
  o << "\n";
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    o << num(r.t[i]);
    for (const auto& p : r.probe) o << "," << num(p[i]);
    o << "\n";
  }
  return o.str();
}


/// The very-short and short-term tables of an acoustic scene.
void write_acoustic_tables(const Tables& T, const std::filesystem::path& dir) {
  std::ostringstream vs;
  vs << "solver,c0,st,peak_pa,pj_pa,rel_err,ct_s\n";
  for (const auto& r : T.very_short)
    vs << r.solver << "," << num(r.c0) << "," << num(r.st) << "," << num(r.peak_pa) << ","
       << num(r.pj_pa) << "," << num(r.rel_err) << "," << num(r.ct_s) << "\n";
  write_file(dir / "very_short.csv", vs.str());

  std::ostringstream wa;
  wa << "c0,pair,window,rms_rel,peak_rel\n";
  for (const auto& r : T.wall_agreement)
    wa << num(r.c0) << "," << r.pair << "," << r.window << "," << num(r.rms_rel) << "," << num(r.peak_rel) << "\n";
  write_file(dir / "wall_agreement.csv", wa.str());

  std::ostringstream im;
  im << "y,window_s,cooker_peregrine_pas,acoustic_pas,sph_pas,foam_pas\n";
  for (const auto& r : T.impulse)
    im << num(r.y) << "," << num(r.window_s) << "," << num(r.cooker_peregrine) << "," << num(r.acoustic)
       << "," << num(r.sph) << "," << num(r.foam) << "\n";
  write_file(dir / "wall_impulse.csv", im.str());

  std::ostringstream st;
  st << "solver,c0,st,peak_pa,peak_abs_pa,y_m,mean_pa,repro_rel,ct_s,status\n";
  for (const auto& r : T.short_term)
    st << r.solver << "," << num(r.c0) << "," << num(r.st) << "," << num(r.peak_pa) << ","
       << num(r.peak_abs_pa) << "," << num(r.y_m) << "," << num(r.mean_pa) << "," << num(r.repro_rel) << ","
       << num(r.ct_s) << ",\"" << r.status << "\"\n";
  write_file(dir / "short_term.csv", st.str());

  const auto& S = T.short_series;
  write_runup_csv(S, dir);
  std::ostringstream cv;
  cv << "t,sph_m2,foam_m2\n";
  for (std::size_t i = 0; i < S.t.size(); ++i)
    cv << num(S.t[i]) << "," << num(S.sph_area[i]) << "," << num(S.foam_area[i]) << "\n";
  write_file(dir / "cavitation.csv", cv.str());
}

/// The long-term tables of an incompressible scene.
void write_long_term_tables(const Inputs& in, const Tables& T, const std::filesystem::path& dir) {
  std::ostringstream lt;
  lt << "solver,fr,regime,runup_m,runup_t_s,h1_m,h1_theory_m,bore_speed_mps,bore_speed_theory_mps,"
        "wall_force_npm,ref_force_npm,ct_s,status\n";
  for (const auto& r : T.long_term)
    lt << r.solver << "," << num(r.fr) << "," << r.regime << "," << num(r.runup_m) << "," << num(r.runup_t_s) << ","
       << num(r.h1_m) << "," << num(r.h1_theory_m) << "," << num(r.bore_speed_mps) << ","
       << num(r.bore_speed_theory_mps) << "," << num(r.wall_force_npm) << "," << num(r.ref_force_npm) << ","
       << num(r.ct_s) << ",\"" << r.status << "\"\n";
  write_file(dir / "long_term.csv", lt.str());

  write_runup_csv(T.short_series, dir);

  if (const auto& E = T.energy) {
    std::ostringstream en;
    en << "t,kinetic,potential,elastic,inflow,removed,dissipated\n";
    for (std::size_t i = 0; i < E->t.size(); ++i)
      en << num(E->t[i]) << "," << num(E->kinetic[i]) << "," << num(E->potential[i]) << "," << num(E->elastic[i])
         << "," << num(E->inflow[i]) << "," << num(E->removed[i]) << "," << num(E->dissipated[i]) << "\n";
    write_file(dir / "energy.csv", en.str());
  }

  // The water depth at the gauges, each run on its own times.
  std::ostringstream ga;
  ga << "solver,t";
  for (double x : in.scene.probes.gauges) ga << ",x=" << num(x);
  ga << "\n";
  for (const Record* r : in.runs()) {
    if (r->gauge_depth.size() != in.scene.probes.gauges.size()) continue;
    for (std::size_t i = 0; i < r->t.size(); ++i) {
      ga << r->solver << "," << num(r->t[i]);
      for (const auto& d : r->gauge_depth) ga << "," << num(d[i]);
      ga << "\n";
    }
  }
  write_file(dir / "gauges.csv", ga.str());

  if (in.scene.experiment.name != scene::ExperimentName::none) write_file(dir / "dam_break.csv", dam_break_csv(T.dam_break));
}

}  // namespace

void write_tables(const Inputs& in, const Tables& T, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  write_file(dir / "scene.toml", in.scene.text);  // the scene as it ran: check and summary read its regime
  if (in.scene.regime() == scene::Regime::acoustic) write_acoustic_tables(T, dir);
  else write_long_term_tables(in, T, dir);

  std::ostringstream ru;

  ru << "solver,scene,settings,ct_s,steps,source\n";
  for (const Record* r : in.runs())
    ru << r->solver << "," << in.scene.name << ",\"" << r->settings << "\"," << num(r->ct_s) << "," << r->steps
       << ",\"" << r->source << "\"\n";
  write_file(dir / "runs.csv", ru.str());

  for (const Record* r : in.runs()) {
    write_file(dir / ("wall_pressure_" + r->solver + ".csv"), wall_pressure_csv(*r));
    std::ostringstream ts;  // the run's other time series
    const bool energy = r->e_kinetic.size() == r->t.size();
    const bool volume = r->water_volume.size() == r->t.size();
    const bool mass = r->water_mass.size() == r->t.size();
    const bool pairs = r->pair_min.size() == r->t.size();
    ts << "t,p_max,p_max_x,p_max_y,wall_force" << (energy ? ",e_kinetic,e_potential,e_elastic" : "")
       << (volume ? ",water_volume" : "") << (mass ? ",water_mass" : "") << (pairs ? ",pair_min" : "")
       << (r->ct.size() == r->t.size() ? ",ct" : "") << "\n";
    for (std::size_t i = 0; i < r->t.size(); ++i) {
      ts << num(r->t[i]) << "," << num(r->p_max[i]) << "," << num(r->p_max_x[i]) << "," << num(r->p_max_y[i]) << ","
         << num(r->wall_force[i]);
      if (energy) ts << "," << num(r->e_kinetic[i]) << "," << num(r->e_potential[i]) << "," << num(r->e_elastic[i]);
      if (volume) ts << "," << num(r->water_volume[i]);
      if (mass) ts << "," << num(r->water_mass[i]);
      if (pairs) ts << "," << num(r->pair_min[i]);
      if (r->ct.size() == r->t.size()) ts << "," << num(r->ct[i]);
      ts << "\n";
    }
    write_file(dir / ("series_" + r->solver + ".csv"), ts.str());
  }
  if (in.scene.regime() == scene::Regime::acoustic) {
    write_file(dir / "wall_pressure_acoustic.csv", wall_pressure_csv(in.acoustic));
    write_file(dir / "tables.md", markdown(in, T));
  } else {
    write_file(dir / "tables.md", long_term_markdown(in, T));
  }
}

}  // namespace impact::compare

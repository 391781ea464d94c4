/// \file case_settings.cpp
/// \brief Scene -> caseSettings.
#include "case_settings.hpp"
#include "case_schema.hpp"

#include "impact/scene/format.hpp"
#include "impact/scene/resources.hpp"

#include <cmath>
#include <sstream>

namespace impact::foam {

namespace {

std::string num(double v) { return number(v, 12); }

int whole_cells(const scene::Scene& s, const std::string& key, double length, double dx) {
  const double n = length / dx;
  const long r = std::lround(n);
  if (r < 1 || std::abs(n - static_cast<double>(r)) > 1e-6 * std::max(1., n)) {
    throw scene::SceneError(s.source + ": " + key + " = " + num(length) +
                            ": must be a whole multiple of [foam] cell = " + num(dx));
  }
  return static_cast<int>(r);
}

}  // namespace

CaseNumbers case_numbers(const scene::Scene& s, const SettingsOptions& opt) {
  CaseNumbers c;
  const auto& g = s.geometry;
  c.dx = s.foam.cell;
  c.nx = whole_cells(s, "[geometry] L", g.L, c.dx);
  const int ny_water = whole_cells(s, "[geometry] h0", g.h0, c.dx);
  const int ny_air = whole_cells(s, "[geometry] height - h0", s.air_layer(), c.dx);
  c.ny = ny_water + ny_air;
  c.y_top = g.height;
  c.z_mid = 0.5 * c.dx;
  c.dt = opt.dt > 0. ? opt.dt : s.foam_dt();
  const double end = opt.end_time > 0. ? opt.end_time : s.run.end_time;
  if (!(end > 0.) || c.dt > end) {
    throw scene::SceneError(s.source + ": end time " + num(end) + " s must exceed the time step " +
                            num(c.dt) + " s");
  }
  // compressibleInterFoam keeps some 60 fields and matrices per cell: about 4 kB.
  scene::require_memory(s, "OpenFOAM cells", static_cast<double>(c.nx) * c.ny, 4000.);
  c.n_steps = std::max(1L, std::lround(end / c.dt));
  c.end_time = static_cast<double>(c.n_steps) * c.dt;
  c.water_R = s.fluid.c0 * s.fluid.c0 / kTemperature;
  c.p_amb = s.fluid.p_atm;
  c.p_min = s.physics.pressure_floor ? s.fluid.p_vapour : kPMin;
  c.water_rho0 = s.fluid.rho0 - c.p_amb / (s.fluid.c0 * s.fluid.c0);
  c.probe_every = std::max(1L, static_cast<long>(std::floor(s.probes.interval / c.dt + 1e-9)));
  // Twenty writes of p and alpha.water over the run, at whole probe intervals.
  c.field_every = std::max(c.probe_every, c.probe_every * std::lround(static_cast<double>(c.n_steps) /
                                                                     (20. * static_cast<double>(c.probe_every))));
  for (double t : s.run.snapshot_times) {
    const long k = std::lround(t / c.dt);
    if (k < 1 || k > c.n_steps) continue;
    c.snapshots.push_back(t);
    c.snapshot_steps.push_back(k);
  }
  return c;
}

std::string case_settings(const scene::Scene& s, const SettingsOptions& opt) {
  const CaseNumbers c = case_numbers(s, opt);
  const auto& g = s.geometry;
  const auto& f = s.fluid;
  std::ostringstream o;
  auto put = [&o](const char* key, const std::string& value, const char* note) {
    o << key;
    for (std::size_t i = std::char_traits<char>::length(key); i < 20; ++i) o << ' ';
    o << value << ";";
    if (note && *note) o << "  // " << note;
    o << "\n";
  };
  o << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
       "  caseSettings: every number of the impact case, written by foam-settings\n"
       "  from " << s.source << " (scene \"" << s.name << "\"). Do not edit: regenerate.\n"
       "\\*---------------------------------------------------------------------------*/\n"
       "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
       "    object      caseSettings;\n}\n\n";
  o << "// Scene\n";
  put("h0", num(g.h0), "still-water depth [m]");
  put("v0", num(g.v0), "impact velocity toward the wall [m/s]");
  put("L", num(g.L), "water length; wall face at x = L [m]");
  put("c0", num(f.c0), "sound speed of the water [m/s]");
  put("rho0", num(f.rho0), "water density at ambient pressure [kg/m3]");
  put("nu", num(f.nu), "kinematic viscosity of the water [m2/s]");
  put("g", num(s.physics.gravity ? f.g : 0.), "gravity along -y [m/s2] (0 when [physics] gravity = false)");
  put("pJ", num(s.p_J()), "Joukowsky pressure rho0 c0 v0 [Pa]");
  o << "\n// Ambient state and derived water properties\n";
  put(schema::key::pAmb, num(c.p_amb), "ambient pressure [fluid] p_atm; gauge = p - pAmb [Pa]");
  put("TAmb", num(kTemperature), "temperature of both phases [K]");
  put(schema::key::pMin, num(c.p_min),
      s.physics.pressure_floor ? "lowest absolute pressure: [fluid] p_vapour ([physics] pressure_floor) [Pa]"
                               : "lowest absolute pressure the solver allows (no [physics] pressure_floor) [Pa]");
  put("waterR", num(c.water_R), "perfectFluid R = c0^2/TAmb, psi = 1/(R T) = 1/c0^2");
  put("waterRho0", num(c.water_rho0), "perfectFluid rho0 = rho0 - pAmb/c0^2, so rho(pAmb) = rho0");
  put("waterMu", num(f.rho0 * f.nu), "dynamic viscosity rho0 nu [Pa s]");
  auto vec = [](double x, double y) { return std::string("(").append(num(x)).append(" ").append(num(y)).append(" 0)"); };
  put("UWater", vec(g.v0, 0.), "initial water velocity");
  put("wallRamp", num(s.foam.wall_ramp_cells * c.dx),
      "initial velocity ramps from 0 at the wall face to v0 over this distance [m]; 0 = none");
  put("gVector", vec(0., s.physics.gravity ? -f.g : 0.), "");
  o << "\n// Mesh: 0 <= x <= L, 0 <= y <= h0 + airLayer, one cell thick\n";
  put(schema::key::cell, num(c.dx), "square cell size [m]");
  put("airLayer", num(s.air_layer()), "air above the still-water level, [geometry] height - h0 [m]");
  put("yTop", num(c.y_top), "top of the domain [m]");
  put(schema::key::zThick, num(c.dx), "slab thickness (one cell) [m]");
  put("zMid", num(c.z_mid), "mid-thickness plane [m]");
  put("nx", std::to_string(c.nx), "");
  put("ny", std::to_string(c.ny), "");
  put("nCells", std::to_string(static_cast<long>(c.nx) * c.ny), "");
  o << "\n// Time\n";
  put(schema::key::deltaT, num(c.dt), "fixed time step [s]");
  put("nSteps", std::to_string(c.n_steps), "");
  put(schema::key::endTime, num(c.end_time), "nSteps deltaT [s]");
  put("halfDeltaT", num(0.5 * c.dt), "");
  o << schema::key::snapshotTimes << "       (";
  for (std::size_t i = 0; i < c.snapshots.size(); ++i) o << (i ? " " : "") << num(c.snapshots[i]);
  o << ");  // run.snapshot_times within the run [s]\n";
  o << "\n// Run checks (foam_case/check-log reads them; the solver does not)\n";
  put(schema::key::checkCourantMax, num(s.checks.courant_max), "[checks] courant_max");
  put(schema::key::checkPressureMax, num(c.p_amb + s.checks.pressure_max * s.p_J()),
      "pAmb + [checks] pressure_max pJ [Pa]");
  o << "\n// Wall probes: the first is the bed probe\n";
  put("probeInterval", num(s.probes.interval), "scene's sampling interval [s]");
  put(schema::key::probeEvery, std::to_string(c.probe_every), "time steps between probe samples");
  const double x_in = g.L - std::max(s.probes.x_offset, 0.5 * c.dx);
  o << "probeHeights        (";
  for (std::size_t i = 0; i < s.probes.heights.size(); ++i) o << (i ? " " : "") << num(s.probes.heights[i]);
  o << ");\n";
  o << "wallProbeLocations  // on the wall face (patchProbes)\n(\n";
  for (double y : s.probes.heights) o << "    (" << num(g.L) << " " << num(y) << " " << num(c.z_mid) << ")\n";
  o << ");\n";
  o << "wallColumnLocations // the centres of the wall's column of cells (run-up)\n(\n";
  for (int j = 0; j < c.ny; ++j)
    o << "    (" << num(g.L - 0.5 * c.dx) << " " << num((j + 0.5) * c.dx) << " " << num(c.z_mid) << ")\n";
  o << ");\n";
  put(schema::key::fieldEvery, std::to_string(c.field_every), "steps between writes of p and alpha.water (area at the floor)");
  o << "cellProbeLocations  // in the water next to the wall (probes)\n(\n";
  for (double y : s.probes.heights) o << "    (" << num(x_in) << " " << num(y) << " " << num(c.z_mid) << ")\n";
  o << ");\n";
  o << "\n// One surfaces function object per snapshot, active for the single step\n"
       "// nearest the snapshot time (OpenFOAM widens the window by dt/2 each side;\n"
       "// system/snapshotSurfaces is the template)\n";
  o << schema::key::snapshotFunctions << "\n{\n";
  for (std::size_t i = 0; i < c.snapshots.size(); ++i) {
    const double tk = static_cast<double>(c.snapshot_steps[i]) * c.dt;
    o << "    " << schema::snapshot_prefix << i << "\n    {\n"
      << "        #include \"snapshotSurfaces\"\n"
      << "        timeStart       " << num(tk - 0.1 * c.dt) << ";  // ST " << num(c.snapshots[i]) << " s\n"
      << "        timeEnd         " << num(tk + 0.1 * c.dt) << ";\n"
      << "    }\n";
  }
  o << "}\n";
  return o.str();
}

}  // namespace impact::foam

/// \file case_settings.cpp
/// \brief Scene -> caseSettings.
#include "case_settings.hpp"
#include "impact/foam/case_schema.hpp"

#include "impact/scene/format.hpp"
#include "impact/scene/resources.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace impact::foam {

namespace {

std::string num(double v) { return number(v, 12); }

/// Cells over `length` (a whole multiple of dx: Scene::foam_refusal holds it).
int whole_cells(double length, double dx) { return static_cast<int>(std::lround(length / dx)); }

/// Rows above the fine region: the fewest rows that fill `length` exactly
/// growing geometrically from dx (the first) by at most kMaxGrowth a row, to
/// at most kMaxStretch dx. Returns the number of rows and sets q, the ratio
/// of one row to the one below (1: square cells).
int graded_rows(double length, double dx, double& q) {
  const int n_max = std::max(1, static_cast<int>(std::floor(length / dx + 1e-9)));
  for (int n = 1; n <= n_max; ++n) {
    q = 1.;
    if (n * dx >= length * (1. - 1e-12)) return n;  // whole square cells (or one short row)
    // dx (q^n - 1) / (q - 1) = length: the sum rises with q
    auto sum = [&](double r) { return dx * (std::pow(r, n) - 1.) / (r - 1.); };
    double lo = 1., hi = 2.;
    while (sum(hi) < length) hi *= 2.;
    for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
      const double mid = 0.5 * (lo + hi);
      (mid > 1. && sum(mid) < length ? lo : hi) = mid;
    }
    q = 0.5 * (lo + hi);
    if (q <= kMaxGrowth && std::pow(q, n - 1) <= kMaxStretch) return n;
  }
  q = 1.;
  return n_max;
}

}  // namespace

CaseNumbers case_numbers(const scene::Scene& s, const SettingsOptions& opt) {
  CaseNumbers c;
  const auto& g = s.geometry;
  c.incompressible = !s.physics.compressible;
  scene::validate(s);  // a scene built or changed in code reaches the case checked too
  if (const std::string why = s.foam_refusal(); !why.empty()) throw scene::SceneError(why);
  c.dx = s.foam.cell;
  c.nx = whole_cells(g.L, c.dx);
  c.ny_water = whole_cells(g.h0, c.dx);
  c.y_top = g.height;
  c.z_mid = 0.5 * c.dx;
  // Square cells up to y_fine; the incompressible case grades the rows above
  // the water and the bulk of its run-up.
  const double fine_target = s.foam_square_top();
  if (!c.incompressible || fine_target >= g.height * (1. - 1e-12)) {
    c.ny_fine = whole_cells(s.air_layer(), c.dx);
    c.y_fine = g.height;
  } else {
    c.ny_fine = static_cast<int>(std::ceil((fine_target - g.h0) / c.dx - 1e-9));
    c.y_fine = g.h0 + c.ny_fine * c.dx;
    double q = 1.;
    c.ny_graded = graded_rows(g.height - c.y_fine, c.dx, q);
    c.grading = std::pow(q, c.ny_graded - 1);
    c.y_edges.reserve(static_cast<std::size_t>(c.ny_water + c.ny_fine + c.ny_graded) + 1);
  }
  c.ny = c.ny_water + c.ny_fine + c.ny_graded;
  for (int j = 0; j <= c.ny_water + c.ny_fine; ++j) c.y_edges.push_back(j * c.dx);
  if (c.ny_graded > 0) {
    const double q = c.ny_graded > 1 ? std::pow(c.grading, 1. / (c.ny_graded - 1)) : 1.;
    double h = c.dx, y = c.y_fine;
    for (int j = 1; j < c.ny_graded; ++j, h *= q) c.y_edges.push_back(y += h);
    c.y_edges.push_back(g.height);
  }
  const double end = opt.end_time > 0. ? opt.end_time : s.run.end_time;
  // compressibleInterFoam keeps some 60 fields and matrices per cell: about
  // 4 kB (interFoam fewer).
  auto check_memory = [&] { scene::require_memory(s, "OpenFOAM cells", static_cast<double>(c.nx) * c.ny, 4000.); };
  if (c.incompressible) {
    // Every function object samples at the step nearest each whole interval
    // of run time (the step is not cut to land on them); the end is a whole
    // number of intervals.
    c.sample_interval = s.probes.interval;
    if (!(end > 0.) || c.sample_interval > end * (1. + 1e-9)) {
      throw scene::SceneError(s.source + ": end time " + num(end) + " s must be at least the [probes] interval " +
                              num(c.sample_interval) + " s");
    }
    check_memory();
    c.n_steps = std::max(1L, std::lround(end / c.sample_interval));
    c.end_time = static_cast<double>(c.n_steps) * c.sample_interval;
    // The first step (it then adapts to [foam] courant): a tenth of the
    // Courant step of the inflow speed plus the wave speed sqrt(g h0).
    const double grav = s.physics.gravity ? s.fluid.g : 0.;
    const double u = g.v0 + std::sqrt(grav * g.h0);
    c.dt = opt.dt > 0. ? opt.dt : 0.1 * std::min(c.sample_interval, s.foam.courant * c.dx / u);
    c.probe_every = 1;
    c.field_every = 0;
    for (double t : s.run.snapshot_times) {
      const long k = std::lround(t / c.sample_interval);
      if (k < 1 || k > c.n_steps) continue;
      c.snapshots.push_back(static_cast<double>(k) * c.sample_interval);
      c.snapshot_steps.push_back(k);
    }
    for (double x : s.probes.gauges) {
      const long i = std::clamp(static_cast<long>(std::floor(x / c.dx + 1e-9)), 0L, static_cast<long>(c.nx) - 1);
      c.gauge_x.push_back((static_cast<double>(i) + 0.5) * c.dx);
    }
    return c;
  }
  c.dt = opt.dt > 0. ? opt.dt : s.foam_dt();
  if (!(end > 0.) || c.dt > end) {
    throw scene::SceneError(s.source + ": end time " + num(end) + " s must exceed the time step " +
                            num(c.dt) + " s");
  }
  check_memory();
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

namespace {

/// The text of a caseSettings dictionary: aligned "key value;  // note" lines.
struct Dict {
  std::ostringstream o;
  void put(const char* key, const std::string& value, const char* note) {
    o << key;
    for (std::size_t i = std::char_traits<char>::length(key); i < 20; ++i) o << ' ';
    o << value << ";";
    if (note && *note) o << "  // " << note;
    o << "\n";
  }
  static std::string vec(double x, double y) {
    return std::string("(").append(num(x)).append(" ").append(num(y)).append(" 0)");
  }
  /// "key (a b c);" on one line (the reader's entries are one-line).
  void list(const char* key, const std::vector<double>& v, const char* note) {
    std::string l = "(";
    for (std::size_t i = 0; i < v.size(); ++i) l.append(i ? " " : "").append(num(v[i]));
    put(key, l + ")", note);
  }
  /// "name // note" then one "(x y z)" line per point.
  void points(const char* name, const char* note, const std::vector<std::pair<double, double>>& xy, double z) {
    o << name;
    for (std::size_t i = std::char_traits<char>::length(name); i < 20; ++i) o << ' ';
    o << "// " << note << "\n(\n";
    for (const auto& [x, y] : xy) o << "    (" << num(x) << " " << num(y) << " " << num(z) << ")\n";
    o << ");\n";
  }
};

void header(Dict& d, const scene::Scene& s) {
  d.o << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
         "  caseSettings: every number of the impact case, written by foam-settings\n"
         "  from " << s.source << " (scene \"" << s.name << "\"). Do not edit: regenerate.\n"
         "\\*---------------------------------------------------------------------------*/\n"
         "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
         "    object      caseSettings;\n}\n\n";
}

/// The solution settings (system/fvSolution and fvSchemes read them).
void solution(Dict& d, const scene::Scene& s) {
  const bool comp = s.physics.compressible;
  d.o << "\n// Solution: the pressure solver, the correctors, the time scheme\n";
  d.put(schema::key::pTolerance, num(s.foam.p_tolerance_or(comp)),
        s.foam.p_tolerance > 0. ? "[foam] p_tolerance" : "the case's own ([foam] p_tolerance = 0)");
  d.put(schema::key::nCorrectors, std::to_string(s.foam.correctors_or(comp)),
        s.foam.correctors > 0 ? "[foam] correctors" : "the case's own ([foam] correctors = 0)");
  d.put(schema::key::ddtScheme,
        s.foam.ddt == scene::TimeScheme::crank_nicolson ? "CrankNicolson 0.9" : "Euler", "[foam] ddt");
}

/// compressibleInterFoam: fixed step, absolute pressure.
std::string compressible_settings(const scene::Scene& s, const CaseNumbers& c) {
  const auto& g = s.geometry;
  const auto& f = s.fluid;
  Dict d;
  auto put = [&d](const char* key, const std::string& value, const char* note) { d.put(key, value, note); };
  auto& o = d.o;
  header(d, s);
  put(schema::key::solver, schema::compressible_solver, "the application Allrun runs ([physics] compressible = true)");
  o << "\n// Scene\n";
  put("h0", num(g.h0), "still-water depth [m]");
  put("v0", num(g.v0), "impact velocity toward the wall [m/s]");
  put("L", num(g.L), "bed length; wall face at x = L [m]");
  put("column", num(g.water_length()), "the water initially fills 0 <= x <= column, 0 <= y <= h0 [m]");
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
  put(schema::key::cavitation, s.physics.pressure_floor ? "barotropic" : "none",
      s.physics.pressure_floor ? "[physics] pressure_floor: the water's density below pVapour follows continuity "
                                 "(impactCompressibleInterFoam; Debian's solver clips at pMin instead)"
                               : "no cavitation model ([physics] pressure_floor = false)");
  put(schema::key::pVapour, num(s.fluid.p_vapour), "[fluid] p_vapour, absolute [Pa]");
  put("waterR", num(c.water_R), "perfectFluid R = c0^2/TAmb, psi = 1/(R T) = 1/c0^2");
  put("waterRho0", num(c.water_rho0), "perfectFluid rho0 = rho0 - pAmb/c0^2, so rho(pAmb) = rho0");
  put("waterMu", num(f.rho0 * f.nu), "dynamic viscosity rho0 nu [Pa s]");
  put("UWater", Dict::vec(g.v0, 0.), "initial water velocity");
  put("wallRamp", num(s.foam.wall_ramp_cells * c.dx),
      "initial velocity ramps from 0 at the wall face to v0 over this distance [m]; 0 = none");
  put("gVector", Dict::vec(0., s.physics.gravity ? -f.g : 0.), "");
  o << "\n// Mesh: 0 <= x <= L, 0 <= y <= h0 + airLayer, one cell thick\n";
  put(schema::key::cell, num(c.dx), "square cell size [m]");
  put("airLayer", num(s.air_layer()), "air above the still-water level, [geometry] height - h0 [m]");
  put("yTop", num(c.y_top), "top of the domain [m]");
  put(schema::key::zThick, num(c.dx), "slab thickness (one cell) [m]");
  put("zMid", num(c.z_mid), "mid-thickness plane [m]");
  put("nx", std::to_string(c.nx), "");
  put("ny", std::to_string(c.ny), "");
  put(schema::key::nCells, std::to_string(static_cast<long>(c.nx) * c.ny), "");
  o << "\n// Time\n";
  put(schema::key::deltaT, num(c.dt), "fixed time step [s]");
  put("nSteps", std::to_string(c.n_steps), "");
  put(schema::key::endTime, num(c.end_time), "nSteps deltaT [s]");
  put("halfDeltaT", num(0.5 * c.dt), "");
  solution(d, s);
  o << schema::key::snapshotTimes << "       (";
  for (std::size_t i = 0; i < c.snapshots.size(); ++i) o << (i ? " " : "") << num(c.snapshots[i]);
  o << ");  // run.snapshot_times within the run [s]\n";
  o << "\n// Run checks (foam_case/check-log reads them; the solver does not)\n";
  put(schema::key::checkCourantMax, num(s.checks.courant_max), "[checks] courant_max");
  put(schema::key::checkPressureMax, num(c.p_amb + s.checks.pressure_max * s.p_J()),
      "pAmb + [checks] pressure_max pJ [Pa]");
  put(schema::key::checkPressureMin, "0", "the absolute pressure stays positive [Pa]");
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
  o << "wallNextColumnLocations // the same in the next column out (run-up of the water two cells thick)\n(\n";
  for (int j = 0; j < c.ny; ++j)
    o << "    (" << num(g.L - 1.5 * c.dx) << " " << num((j + 0.5) * c.dx) << " " << num(c.z_mid) << ")\n";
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

/// interFoam: adaptive step, gauge pressure, the inflow at x = 0.
std::string incompressible_settings(const scene::Scene& s, const CaseNumbers& c) {
  const auto& g = s.geometry;
  const auto& f = s.fluid;
  const double grav = s.physics.gravity ? f.g : 0.;
  Dict d;
  auto put = [&d](const char* key, const std::string& value, const char* note) { d.put(key, value, note); };
  auto& o = d.o;
  header(d, s);
  put(schema::key::solver, schema::incompressible_solver,
      "the application Allrun runs ([physics] compressible = false; files of incompressible/)");
  o << "\n// Scene\n";
  put("h0", num(g.h0), "inflow depth and initial depth [m]");
  put("v0", num(g.v0), "inflow velocity and initial velocity toward the wall [m/s]");
  put("L", num(g.L), "channel length; inlet (or a tank's back wall) at x = 0, wall face at x = L [m]");
  put("column", num(g.water_length()), "the water initially fills 0 <= x <= column, 0 <= y <= h0 [m]");
  put(schema::key::back, scene::to_string(g.back), "[geometry] back: x = 0 is the open inlet (open) or a wall (wall)");
  put("backPatch", g.tank() ? "wall" : "patch", "the mesh type of the two x = 0 patches");
  put("rho0", num(f.rho0), "water density [kg/m3]");
  put("nu", num(f.nu), "kinematic viscosity of the water [m2/s]");
  put("g", num(grav), "gravity along -y [m/s2] (0 when [physics] gravity = false)");
  put("flowRate", num(g.v0 * g.h0), "inflow v0 h0 per width [m2/s]");
  o << "\n// Phases (incompressible) and the initial state\n";
  put(schema::key::pAmb, "0", "p is the gauge pressure: interFoam solves p - p_atm [Pa]");
  put("rhoAir", num(kAirRho), "air density [kg/m3]");
  put("nuAir", num(kAirNu), "air kinematic viscosity [m2/s]");
  put("sigma", num(kSigma), "surface tension [N/m]");
  put("UWater", Dict::vec(g.v0, 0.), "inflow and initial water velocity");
  put("wallRamp", num(s.foam.wall_ramp_cells * c.dx),
      "initial velocity ramps from 0 at the wall face to v0 over this distance [m]; 0 = none");
  put("gVector", Dict::vec(0., -grav), "");
  o << "\n// Mesh: 0 <= x <= L, 0 <= y <= yTop, one cell thick: square cells up to\n"
       "// yFine, then rows growing geometrically to the top (airGrading)\n";
  put(schema::key::cell, num(c.dx), "square cell size [m]");
  put("airLayer", num(s.air_layer()), "air above the inflow level, [geometry] height - h0 [m]");
  put("yTop", num(c.y_top), "top of the domain [m]");
  put("yFine", num(c.y_fine), "top of the square cells: h0 + max(h0, v0^2/2g) in whole cells [m]");
  put(schema::key::zThick, num(c.dx), "slab thickness (one cell) [m]");
  put("zMid", num(c.z_mid), "mid-thickness plane [m]");
  put("nx", std::to_string(c.nx), "");
  put("nyWater", std::to_string(c.ny_water), "rows below h0");
  put("nyAir", std::to_string(c.ny_fine + c.ny_graded), "rows above h0");
  if (c.ny_graded > 0) {
    put("airGrading",
        "((" + num(c.y_fine - g.h0) + " " + std::to_string(c.ny_fine) + " 1) (" + num(g.height - c.y_fine) + " " +
            std::to_string(c.ny_graded) + " " + num(c.grading) + "))",
        "blockMesh sections above h0: (length rows last/first)");
  } else {
    put("airGrading", "1", "square cells up to the top");
  }
  put("ny", std::to_string(c.ny), "");
  put(schema::key::nCells, std::to_string(static_cast<long>(c.nx) * c.ny), "");
  d.list(schema::key::yEdges, c.y_edges, "y of the cell edges of a column [m]");
  o << "\n// Time: adaptive step, at most sampleInterval; every function object\n"
       "// samples at the step nearest each whole sampleInterval\n";
  put(schema::key::deltaT, num(c.dt), "first time step [s]");
  put(schema::key::maxCo, num(s.foam.courant), "[foam] courant");
  put("maxAlphaCo", num(s.foam.courant), "[foam] courant");
  solution(d, s);
  put(schema::key::sampleInterval, num(c.sample_interval), "[probes] interval [s]");
  put("nSamples", std::to_string(c.n_steps), "");
  put(schema::key::endTime, num(c.end_time), "nSamples sampleInterval [s]");
  d.list(schema::key::snapshotTimes, c.snapshots, "run.snapshot_times within the run, at whole samples [s]");
  o << "\n// Run checks (foam_case/check-log reads them; the solver does not)\n";
  const double scale = f.rho0 * grav * g.height + f.rho0 * g.v0 * g.v0;
  put(schema::key::checkCourantMax, num(s.checks.courant_max), "[checks] courant_max");
  put(schema::key::checkPressureMax, num(s.checks.pressure_max * scale),
      "[checks] pressure_max (rho0 g height + rho0 v0^2) [Pa]");
  put(schema::key::checkPressureMin, num(-s.checks.pressure_max * scale), "-checkPressureMax [Pa]");
  o << "\n// Probes: the first wall probe is the bed probe\n";
  put("probeInterval", num(s.probes.interval), "scene's sampling interval [s]");
  d.list("probeHeights", s.probes.heights, "");
  std::vector<std::pair<double, double>> wall, column, next_column, inside, gauges;
  const double x_in = g.L - std::max(s.probes.x_offset, 0.5 * c.dx);
  for (double y : s.probes.heights) {
    wall.emplace_back(g.L, y);
    inside.emplace_back(x_in, y);
  }
  auto centre = [&c](int j) { return 0.5 * (c.y_edges[j] + c.y_edges[j + 1]); };
  for (int j = 0; j < c.ny; ++j) column.emplace_back(g.L - 0.5 * c.dx, centre(j));
  for (int j = 0; j < c.ny; ++j) next_column.emplace_back(g.L - 1.5 * c.dx, centre(j));
  for (double x : c.gauge_x)
    for (int j = 0; j < c.ny; ++j) gauges.emplace_back(x, centre(j));
  d.points("wallProbeLocations", "on the wall face (patchProbes)", wall, c.z_mid);
  d.points("wallColumnLocations", "the centres of the wall's column of cells (run-up)", column, c.z_mid);
  d.points("wallNextColumnLocations", "the same in the next column out (run-up of the water two cells thick)",
           next_column, c.z_mid);
  d.points("cellProbeLocations", "in the water next to the wall (probes)", inside, c.z_mid);
  d.list(schema::key::gaugeX, s.probes.gauges, "[probes] gauges: water depth = integral of alpha.water dy [m]");
  d.list(schema::key::gaugeCellX, c.gauge_x, "the centre of the column of cells each gauge reads [m]");
  d.points("gaugeLocations", "the cell centres of each gauge's column, gauge by gauge", gauges, c.z_mid);
  o << "\n// One surfaces function object per snapshot, active for the one step\n"
       "// nearest the snapshot time (OpenFOAM widens the window [timeStart,\n"
       "// timeEnd] by half a step each side; system/snapshotSurfaces is the template)\n";
  o << schema::key::snapshotFunctions << "\n{\n";
  for (std::size_t i = 0; i < c.snapshots.size(); ++i) {
    const double tk = c.snapshots[i];
    o << "    " << schema::snapshot_prefix << i << "\n    {\n"
      << "        #include \"snapshotSurfaces\"\n"
      << "        timeStart       " << num(tk) << ";  // ST " << num(tk) << " s\n"
      << "        timeEnd         " << num(tk) << ";\n"
      << "    }\n";
  }
  o << "}\n";
  return o.str();
}

}  // namespace

std::string case_settings(const scene::Scene& s, const SettingsOptions& opt) {
  const CaseNumbers c = case_numbers(s, opt);
  return c.incompressible ? incompressible_settings(s, c) : compressible_settings(s, c);
}

}  // namespace impact::foam

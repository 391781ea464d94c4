/// \file scene.hpp
/// \brief The scene file: one TOML file describes one impact, parsed once into
///        a validated, immutable `Scene` value that every room of the suite uses.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace impact::scene {

/// \brief Raised for any problem with a scene: the message names the file, the
///        key, the offending value and what would have been allowed.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Wall treatment of the SPH solver.
enum class Boundary {
  paper,  ///< fixed particles whose density follows the continuity equation (the paper's)
  adami,  ///< Adami, Hu & Adams (2012): wall pressure extrapolated from the fluid, free-slip
  /// Zhang, Hu & Adams (2017): each fluid neighbour sees the wall with its own
  /// pressure plus the head and its normal velocity mirrored (free slip)
  riemann,
};

/// Front-capturing option of the SPH momentum equation.
enum class Front {
  none,     ///< the paper's scheme as written
  riemann,  ///< Zhang, Hu & Adams (2017) low-dissipation Riemann pressure in the momentum equation
};

/// The SPH smoothing kernel.
enum class SmoothingKernel {
  cubic_spline,  ///< the paper's
  wendland,      ///< Wendland C2: no pairing instability
};

/// Which fluid particles [physics] shifting moves.
enum class ShiftingScope {
  tension,  ///< only those in tension (p < 0): the impact's compression is left as the scheme makes it
  /// every fluid particle (the delta+ scheme as published): the pairing of
  /// long runs under gravity; free-surface particles by the anti-clumping
  /// part of their neighbours closer than d0 alone (thin sheets, spray)
  all,
};

/// OpenFOAM's time scheme ([foam] ddt).
enum class TimeScheme {
  euler,           ///< implicit Euler (first order)
  crank_nicolson,  ///< Crank-Nicolson off-centred by 0.9 (near second order; the only other one MULES takes)
};

[[nodiscard]] const char* to_string(TimeScheme t) noexcept;
[[nodiscard]] const char* to_string(Boundary b) noexcept;
[[nodiscard]] const char* to_string(Front f) noexcept;
[[nodiscard]] const char* to_string(ShiftingScope s) noexcept;
[[nodiscard]] const char* to_string(SmoothingKernel k) noexcept;

/// What closes the domain at x = 0 ([geometry] back).
enum class BackEnd {
  open,  ///< nothing: the layer's back end is free (or the inflow feeds it)
  wall,  ///< a free-slip wall with its face at x = 0 (a tank)
};

[[nodiscard]] const char* to_string(BackEnd b) noexcept;

/// [geometry]: the water, the bed and the walls. The bed runs from x = 0 to
/// the wall face at x = L; the water fills 0 <= x <= column, 0 <= y <= h0 and
/// moves at v0 toward the wall (a dam break: v0 = 0, back = "wall",
/// column < L, the bed ahead of the column dry).
struct Geometry {
  double h0 = 0.5;  ///< still-water depth [m]
  double v0 = 10.;  ///< impact velocity toward the wall [m/s]
  double L = 4.;    ///< length of the bed; the wall face sits at x = L [m]
  /// Height of the domain above the bed: the top of the SPH wall and of the
  /// Eulerian domain (air above the water up to here) [m]; 2 h0 when unset.
  double height = 1.;
  double column = 0.;  ///< the water's length from x = 0 [m]; 0 (unset) = L
  BackEnd back = BackEnd::open;
  /// The water's initial length from x = 0: column, or L when unset.
  [[nodiscard]] double water_length() const noexcept { return column > 0. ? column : L; }
  /// A closed tank: a wall at x = 0 (a dam break), no bore theory.
  [[nodiscard]] bool tank() const noexcept { return back == BackEnd::wall; }
};

/// [fluid]: water properties.
struct Fluid {
  double rho0 = 1000.;  ///< reference density [kg/m3]
  double nu = 1e-6;     ///< kinematic viscosity [m2/s]
  double g = 9.81;      ///< gravity magnitude, acting along -y [m/s2]
  double c0 = 1400.;    ///< sound speed [m/s]
  double gamma = 7.;    ///< Tait exponent [-]
  double p_atm = 1e5;       ///< ambient (atmospheric) pressure; gauge = absolute - p_atm [Pa]
  double p_vapour = 2.34e3; ///< vapour pressure: the absolute pressure water cavitates at [Pa]
};

/// [physics]: which terms a scene needs; everything else costs nothing.
struct Physics {
  bool gravity = false;
  bool viscosity = false;
  bool density_diffusion = false;
  bool lennard_jones = false;
  /// A steady supply at x = 0 of water of depth h0 and speed v0 (the open
  /// channel of the long term). SPH: an inflow buffer behind x = 0;
  /// OpenFOAM: an inlet patch with that depth and velocity.
  bool inflow = false;
  /// The water's compressibility is part of the physics (the acoustic very
  /// short and short terms): OpenFOAM runs compressibleInterFoam and c0 is
  /// the real sound speed. false: the flow is incompressible (the long term),
  /// OpenFOAM runs interFoam, and the SPH's c0 is an artificial sound speed
  /// whose Mach number and density variation each run reports.
  bool compressible = true;
  /// Cavitation: no water pressure below the vapour pressure, p >= p_vapour -
  /// p_atm gauge (SPH: the EOS and the wall's extrapolated pressure are
  /// clamped; OpenFOAM: pMin = p_vapour absolute).
  bool pressure_floor = false;
  /// SPH particle shifting (Sun et al. 2017): particles in tension nudged
  /// down their concentration gradient each step, against clumping.
  bool shifting = false;
};

/// [sph]: numerics of the Lagrangian solver.
struct Sph {
  double d0 = 0.005;       ///< initial particle spacing [m]
  double h_over_d0 = 1.3;  ///< smoothing length over spacing [-]
  SmoothingKernel kernel = SmoothingKernel::cubic_spline;
  double xi = 0.1;         ///< Molteni-Colagrossi density diffusion coefficient [-]
  /// Subtract the hydrostatic difference inside the diffusion terms (the
  /// density diffusion's density jump, Antuono et al. 2012; the Riemann
  /// continuity term's pressure jump), so that a fluid at rest under gravity
  /// stays at rest.
  bool diffusion_hydrostatic = false;
  double cfl = 0.25;       ///< Courant number of eq. (7) [-]
  double lj_D = 24.525;    ///< Lennard-Jones strength D [m2/s2]; the paper uses 5 g h0
  int lj_p1 = 12;          ///< Lennard-Jones repulsive exponent
  int lj_p2 = 6;           ///< Lennard-Jones attractive exponent
  Boundary boundary = Boundary::adami;
  Front front = Front::none;
  ShiftingScope shifting_scope = ShiftingScope::tension;  ///< with [physics] shifting
  double riemann_eta = 3.;  ///< limiter of the Riemann dissipation, beta = min(eta dU / c, 1)
  /// The continuity equation's Riemann dissipation (Zhang, Hu & Adams 2017),
  /// unlimited: a diffusion of the pressure jump of each pair (its hydrostatic
  /// part removed with diffusion_hydrostatic).
  bool riemann_continuity = false;
  /// The Riemann terms (front = "riemann", riemann_continuity) on the pair's
  /// states reconstructed to its midpoint from renormalised gradients of
  /// pressure and velocity (linear, unlimited): no dissipation in a linear
  /// field, the hydrostatic one included.
  bool riemann_reconstruction = false;
  int threads = 0;          ///< OpenMP threads; 0: `sph run` takes the cores free when it starts (at least 1)
};

/// [run]: how long and what to keep.
struct Run {
  double end_time = 1e-3;               ///< simulated time from impact [s]
  std::vector<double> snapshot_times;  ///< ST of the field snapshots [s]
};

/// [probes]: wall-pressure sampling, the same for both solvers.
struct Probes {
  std::vector<double> heights;  ///< y of each wall probe [m]; the first is "the bed probe"
  double interval = 1e-5;       ///< sampling interval [s]
  double x_offset = 0.;         ///< distance of the probes from the wall face into the water [m]
  double min_kernel_sum = 0.1;  ///< below this Shepard sum (sum W V) a probe reads as empty
  /// x of the water-depth gauges [m], 0 < x < L (the reflected bore's
  /// height and speed are read between them); may be empty.
  std::vector<double> gauges;
};

/// What a particle leaving the domain box does to an SPH run.
enum class Escape {
  stop,    ///< the run stops, naming the particle
  remove,  ///< the particle is removed and counted
};

[[nodiscard]] const char* to_string(Escape e) noexcept;

/// [checks]: when a run stops as failed. The SPH run checks every step; the
/// OpenFOAM case's log is checked while it runs and again at its end.
struct Checks {
  double density_min = 0.8;   ///< fluid density below this many rho0 stops the run
  double density_max = 1.25;  ///< fluid density above this many rho0 stops the run
  double dt_min = 1e-3;       ///< a step below this fraction of the initial estimate stops the run
  double pair_min = 0.05;     ///< two fluid particles closer than this many d0 stop the run (clumping)
  Escape escape = Escape::stop;  ///< a fluid particle outside the domain box
  double courant_max = 1.0;   ///< OpenFOAM: a Courant number above this stops the run
  double pressure_max = 4.0;  ///< OpenFOAM: a pressure above this many p_J (gauge) stops the run
};

/// [foam]: the Eulerian case.
struct Foam {
  double cell = 0.01;        ///< square cell size [m]
  double dt = 0.;            ///< fixed time step [s]; 0 = 0.3 cell / c0
  /// Initial water velocity ramped from 0 at the wall face to v0 over this
  /// many cells (0 = the sudden stop as posed). The scheme rings on the t = 0
  /// velocity jump at the wall (a 1.23 p_J start-up spike at 0.01 m cells);
  /// a 3-cell ramp removes it at the cost of 1.5 cells of the layer's momentum.
  int wall_ramp_cells = 0;
  /// interFoam's adaptive step: maxCo = maxAlphaCo = this (only in scenes
  /// with [physics] compressible = false, where the step is adaptive).
  double courant = 0.5;
  /// Absolute tolerance of the pressure solver (p_rgh and its final
  /// corrector); 0 = the case's own (1e-9 compressibleInterFoam, 1e-6 interFoam).
  double p_tolerance = 0.;
  /// PIMPLE pressure correctors per step; 0 = the case's own (1
  /// compressibleInterFoam, 2 interFoam).
  int correctors = 0;
  TimeScheme ddt = TimeScheme::euler;  ///< the time scheme
  /// The values the case runs with, the case's defaults filled in.
  [[nodiscard]] double p_tolerance_or(bool compressible) const noexcept {
    return p_tolerance > 0. ? p_tolerance : compressible ? 1e-9 : 1e-6;
  }
  [[nodiscard]] int correctors_or(bool compressible) const noexcept {
    return correctors > 0 ? correctors : compressible ? 1 : 2;
  }
};

/// The measurements a dam break is compared with ([experiment] name; the
/// files are in the repository's data/).
enum class ExperimentName {
  none,          ///< no [experiment] table: compared with no experiment
  martin_moyce,  ///< Martin & Moyce (1952), n^2 = 2: the surge front and the residual column height
  lobovsky,      ///< Lobovsky et al. (2014), H = 0.3 m: the pressure on the far wall at four heights
};

[[nodiscard]] const char* to_string(ExperimentName e) noexcept;

/// [experiment]: which experiment a tank ([geometry] back = "wall") is held to.
struct Experiment {
  ExperimentName name = ExperimentName::none;
};

/// What a scene is, and so which runs and tables it has.
enum class Regime {
  acoustic,   ///< [physics] compressible: the very short term, and the short term when the run reaches it
  long_term,  ///< incompressible, an open channel fed at x = 0: the jet or the reflected bore
  tank,       ///< incompressible, [geometry] back = "wall": a dam break
};

[[nodiscard]] const char* to_string(Regime r) noexcept;

/// The short term's sampling times [s]: an acoustic run that reaches the
/// first is a short-term run.
inline constexpr double kShortTermTimes[] = {0.009, 0.010};
/// A short-term run is repeated with v0 times this (repro_rel).
inline constexpr double kReproFactor = 1.01;

/// \brief A scene. `load` and `parse` build it validated; one built or
///        changed in code (the tests, the benchmarks) is validated by the
///        solvers themselves: the SPH Solver and the OpenFOAM case's settings
///        call `validate` on the scene they are given, so no scene reaches a
///        solver unchecked.
struct Scene {
  std::string name;         ///< file stem, e.g. "impact-c1400"
  std::string source;       ///< where it was read from (a path, or a label for text)
  std::string text;         ///< the file's text, stored in every output for provenance
  std::string title;        ///< free text from the file

  Geometry geometry;
  Fluid fluid;
  Physics physics;
  Sph sph;
  Run run;
  Probes probes;
  Checks checks;
  Foam foam;
  Experiment experiment;

  // Derived values.
  [[nodiscard]] double h() const noexcept { return sph.h_over_d0 * sph.d0; }
  /// Joukowsky pressure rho0 c0 v0 [Pa].
  [[nodiscard]] double p_J() const noexcept { return fluid.rho0 * fluid.c0 * geometry.v0; }
  /// The pressure floor as a gauge pressure, p_vapour - p_atm [Pa]; -inf
  /// without [physics] pressure_floor.
  [[nodiscard]] double pressure_floor() const noexcept;
  /// Acoustic time h0 / c0 [s].
  [[nodiscard]] double acoustic_time() const noexcept { return geometry.h0 / fluid.c0; }
  /// Air above the still-water level up to the domain's top [m].
  [[nodiscard]] double air_layer() const noexcept { return geometry.height - geometry.h0; }
  /// Hydrostatic pressure of the still layer at height y [Pa] (0 above it, and without gravity).
  [[nodiscard]] double hydrostatic(double y) const noexcept;
  /// Froude number v0 / sqrt(g h0).
  [[nodiscard]] double froude() const noexcept;
  /// Fluid lattice columns (over [geometry] column) and rows.
  [[nodiscard]] int fluid_nx() const noexcept;
  [[nodiscard]] int fluid_ny() const noexcept;
  /// Boundary layers needed to fill the kernel support 2h.
  [[nodiscard]] int boundary_layers() const noexcept;
  /// Columns of the SPH inflow buffer behind x = 0 (the kernel support), 0
  /// without [physics] inflow.
  [[nodiscard]] int inflow_layers() const noexcept;
  /// Particles of the impact set-up, fluid and boundary (bed, corner, wall up
  /// to height, the inflow buffer, the back wall and its corner).
  [[nodiscard]] std::size_t sph_particle_count() const noexcept;
  /// Particles the inflow brings in over the whole run (0 without inflow).
  [[nodiscard]] std::size_t sph_inflow_count() const noexcept;
  /// The SPH domain box a fluid particle must stay in: -L <= x <= L + t and
  /// -t <= y <= 2 height, t the boundary thickness (boundary_layers() d0).
  struct Box {
    double x0, x1, y0, y1;
  };
  [[nodiscard]] Box domain_box() const noexcept;
  /// Estimate of the initial SPH time step, eq. (7) with |v| = v0, zeta = 0.
  [[nodiscard]] double sph_dt_estimate() const noexcept;
  /// Eulerian time step: foam.dt, or 0.3 cell / c0 when unset.
  [[nodiscard]] double foam_dt() const noexcept;

  // The decisions every room takes from a scene (scene/src/decisions.cpp).
  [[nodiscard]] Regime regime() const noexcept;
  /// An acoustic run to kShortTermTimes[0] or later: it has the short-term
  /// tables and runs a second time with v0 x kReproFactor.
  [[nodiscard]] bool reaches_short_term() const noexcept;
  /// The override of that second run, "geometry.v0=<v0 x kReproFactor>".
  [[nodiscard]] std::string repro_override() const;
  /// Why the OpenFOAM case cannot run this scene (the SPH can), or empty:
  /// compressibleInterFoam has no inlet and an open back end; interFoam's
  /// case is the inflow channel or a tank.
  [[nodiscard]] std::string foam_refusal() const;
  /// The top of the OpenFOAM case's square cells in an incompressible scene
  /// (graded rows above): h0 + max(h0, v0^2 / 2g), the water and the bulk of
  /// its run-up; infinite without gravity. A compressible case is square to
  /// its top.
  [[nodiscard]] double foam_square_top() const noexcept;
  /// The overrides of a quick run (coarse resolutions): an acoustic scene at
  /// d0 = 0.02 m and 0.025 m cells with its domain 0.8 m tall; a long-term
  /// scene at 0.05 m to 0.5 s; a tank at the coarsest spacing that divides
  /// its L, h0 and column (to 1e-7 m) and is at most a tenth of its column's
  /// width and height, to half its end time, sampled every 1e-3 s.
  [[nodiscard]] std::vector<std::string> quick_overrides() const;
};

/// \brief Read and validate a scene file, after applying "table.key=value"
///        overrides (see apply_overrides). The scene is named `name`, or the
///        file's stem when empty. Throws SceneError.
[[nodiscard]] Scene load(const std::filesystem::path& path,
                         const std::vector<std::string>& overrides = {},
                         const std::string& name = "");

/// \brief Validate scene text; `source` names it in error messages. Throws SceneError.
[[nodiscard]] Scene parse(const std::string& text, const std::string& source,
                          const std::string& name = "scene");

/// \brief Re-check a Scene built or changed in code (tests, studies). Throws SceneError.
void validate(const Scene& s);

}  // namespace impact::scene

namespace impact::scene {
/// \brief Apply "table.key=value" overrides (value in TOML syntax) to scene
///        text, returning the new text; the stored scene text then shows them.
///        Throws SceneError naming a malformed override.
[[nodiscard]] std::string apply_overrides(const std::string& text, const std::string& source,
                                          const std::vector<std::string>& overrides);
}  // namespace impact::scene

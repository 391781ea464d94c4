/// \file solver.cpp
/// \brief The solver's stages: state refresh, the pair pass of the chosen
///        terms, the time step, and eq. (5) through the integrator.
#include "impact/sph/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "impact/scene/format.hpp"
#include "impact/sph/checks.hpp"


namespace impact::sph {

namespace {
int threads_of(const scene::Scene& s, const SolverOptions& o) {
  return s.sph.threads > 0 ? s.sph.threads : o.threads > 0 ? o.threads : omp_get_max_threads();
}

// The [physics] terms a pass includes, one bit each.
enum TermBit : int {
  kViscosity = 1,
  kDiffusion = 2,
  kLennardJones = 4,
  kRiemann = 8,
  kShiftSums = 16,
  kRiemannContinuity = 32,
  kMirrorWall = 64,  // not a term: the Riemann wall's state per pair ([sph] boundary = "riemann")
  kReconstruct = 128,  // the Riemann terms on reconstructed jumps ([sph] riemann_reconstruction)
};
constexpr std::size_t kPasses = 256;

/// The term when the scene asks for it, else `Off`.
template <bool On, class T>
auto term_if(const T& term) {
  if constexpr (On) return term;
  else return Off{};
}
}  // namespace

template <std::size_t I>
constexpr Solver::PairPass Solver::pass_entry() {
  constexpr int m = static_cast<int>(I);
  // the reconstruction acts on the Riemann terms only: a scene without them
  // cannot ask for it (scene::validate), and no pass is made for it
  if constexpr ((m & kReconstruct) != 0 && (m & (kRiemann | kRiemannContinuity)) == 0) return nullptr;
  else return &Solver::pair_pass<m>;
}

Solver::Solver(const scene::Scene& s, Particles particles, SolverOptions opt)
    : scene_((scene::validate(s), s)),  // a scene built or changed in code is checked as a file's is
      opt_(opt),
      threads_(threads_of(s, opt)),
      g_(s.physics.gravity ? s.fluid.g : 0.),
      boundary_evolves_(s.sph.boundary == scene::Boundary::paper),
      P_(std::move(particles)),
      W_(s.h(), s.sph.kernel == scene::SmoothingKernel::wendland ? KernelShape::wendland_c2
                                                                 : KernelShape::cubic_spline),
      eos_(s.fluid.rho0, s.fluid.c0, s.fluid.gamma),
      integrator_(boundary_evolves_, opt.periodic, threads_),
      inflow_(s),
      p_floor_(s.pressure_floor()) {
  const Real h = s.h(), c0 = s.fluid.c0;
  using P = PairReal;  // the terms' coefficients in the pair pass's precision
  diffusion_ = {static_cast<P>(s.sph.xi * h * c0),
                static_cast<P>((s.physics.gravity && s.sph.diffusion_hydrostatic) ? s.fluid.g / (c0 * c0) : 0.)};
  viscosity_ = {static_cast<P>(19.6 * s.fluid.nu), static_cast<P>(0.01 * h * h)};
  riemann_ = {static_cast<P>(c0), static_cast<P>(s.sph.riemann_eta / c0)};
  riemann_continuity_ = {static_cast<P>(1. / c0),
                         static_cast<P>((s.physics.gravity && s.sph.diffusion_hydrostatic) ? s.fluid.rho0 * s.fluid.g : 0.)};
  mirror_wall_ = {nullptr, nullptr, g_, 1. / (c0 * c0), p_floor_};
  lennard_jones_ = {static_cast<P>(s.sph.lj_D), static_cast<P>(s.sph.d0), s.sph.lj_p1, s.sph.lj_p2};
  // The flow's speed scale: v0, or for water let go at rest (a dam break) the
  // collapsing column's front speed 2 sqrt(g h0).
  const double u_scale = s.geometry.v0 > 0. ? s.geometry.v0 : 2. * std::sqrt(s.fluid.g * s.geometry.h0);
  shifting_.coeff = 4. * h * u_scale;
  shifting_.inv_w_d0 = 1. / W_.W(s.sph.d0);
  shifting_.max_step = 0.05 * h;
  shifting_.surface_anticlumping = s.sph.shifting_scope == scene::ShiftingScope::all;

  static constexpr auto table = pass_table(std::make_index_sequence<kPasses>{});
  const int mask = (s.physics.viscosity ? kViscosity : 0) | (s.physics.density_diffusion ? kDiffusion : 0) |
                   (s.physics.lennard_jones ? kLennardJones : 0) |
                   (s.sph.front == scene::Front::riemann ? kRiemann : 0) |
                   (s.sph.riemann_continuity ? kRiemannContinuity : 0) |
                   (s.sph.boundary == scene::Boundary::riemann ? kMirrorWall : 0) |
                   (s.sph.riemann_reconstruction ? kReconstruct : 0);
  pass_ = table[static_cast<std::size_t>(mask)];
  // The shifting's sums ride on the corrector's pass when every particle is
  // shifted; in tension only, shift() gathers them for those particles alone.
  shift_all_ = s.physics.shifting && s.sph.shifting_scope == scene::ShiftingScope::all;
  pass_shift_ = table[static_cast<std::size_t>(mask | (shift_all_ ? kShiftSums : 0))];

  const std::size_t n = P_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_water(P_.kind[i])) P_.u[i] = P_.v[i] = 0.;
  }
  // The inflow's particles join within this capacity: no allocation in the time loop.
  const std::size_t cap = n + s.sph_inflow_count();
  P_.reserve(cap);
  scratch_.reserve(cap);
  for (auto* a : {&rates_, &predicted_, &term_rates_}) a->reserve(cap);
  term_r2min_.reserve(cap);
  sides_.reserve(cap);
  r2min_.reserve(cap);
  fluid_.reserve(cap);
  if (s.physics.shifting) shift_sums_.reserve(cap);
  if (s.sph.riemann_reconstruction) {
    grad_sums_.reserve(cap);
    grads_.reserve(cap);
  }
  if (s.physics.shifting && s.sph.shifting_scope == scene::ShiftingScope::all) near_surface_.reserve(cap);
  dt_floor_ = s.checks.dt_min * s.sph_dt_estimate();
  rebuild();
  refresh_state();
}

void Solver::rebuild() {
  const std::size_t n = P_.size();
  for (auto* a : {&rates_, &predicted_}) a->resize(n);
  sides_.resize(n);
  r2min_.assign(n, std::numeric_limits<Real>::infinity());
  if (scene_.physics.shifting) shift_sums_.resize(n);
  if (scene_.sph.riemann_reconstruction) {
    grad_sums_.resize(n);
    grads_.resize(n);
  }
  if (scene_.physics.shifting && scene_.sph.shifting_scope == scene::ShiftingScope::all) near_surface_.resize(n);
  const Real skin = opt_.skin_over_h * W_.h();
  cells_.build(P_.x, P_.y, W_.support() + skin, opt_.periodic);
  P_.permute(cells_.sorted(), scratch_, threads_);
  // The arrays now follow the cell order: rebuild so that sorted() is the identity.
  cells_.build(P_.x, P_.y, W_.support() + skin, opt_.periodic);
  // Two boundary particles give each other nothing that is used unless
  // boundary densities evolve: such pairs stay out of the list.
  fluid_.resize(P_.size());
  for (std::size_t i = 0; i < P_.size(); ++i) fluid_[i] = P_.kind[i] == Kind::fluid ? 1 : 0;
  pairs_list_.build(cells_, P_.x, P_.y, W_.support(), skin, threads_,
                    boundary_evolves_ ? nullptr : fluid_.data());
  if (!boundary_evolves_) wall_.build(P_, cells_, W_.support() + skin);
  last_rebuild_ = steps_;
}

bool Solver::stale_after(Real dt) const {
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  const Real lim = pairs_list_.max_move2(), half_dt2 = 0.5 * dt * dt;
  const auto& xb = pairs_list_.built_x();
  const auto& yb = pairs_list_.built_y();
  const Real L = opt_.periodic.period();
  int stale = 0;
#pragma omp parallel for schedule(static) reduction(| : stale) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!is_water(P_.kind[i])) continue;
    const Real a = P_.kind[i] == Kind::fluid ? half_dt2 : 0.;  // the buffer moves at its imposed speed
    const Real dx = P_.x[i] + dt * P_.u[i] + a * rates_[i].ax - xb[i];
    Real dy = P_.y[i] + dt * P_.v[i] + a * rates_[i].ay - yb[i];
    if (opt_.periodic.y) dy -= L * std::round(dy / L);
    stale |= (dx * dx + dy * dy > lim) ? 1 : 0;
  }
  return stale != 0;
}

void Solver::set_side(std::ptrdiff_t i) {
  using P = PairReal;  // the pair pass's precision
  const Real r = P_.rho[i], inv = 1. / r;
  sides_[i] = {static_cast<P>(P_.u[i]),    static_cast<P>(P_.v[i]),    static_cast<P>(P_.log_rho[i]),
               static_cast<P>(r),          static_cast<P>(inv),        static_cast<P>(P_.mass[i]),
               static_cast<P>(P_.mass[i] * inv), static_cast<P>(P_.p[i] * inv * inv)};
}

void Solver::refresh_particle(std::ptrdiff_t i) {
  if (evolves(P_.kind[i])) {
    P_.rho[i] = std::exp(P_.log_rho[i]);
    P_.p[i] = std::max(eos_.pressure(P_.rho[i]), p_floor_);  // eq. (4), floored
  }
  // Adami's wall state (also kept with the Riemann wall, for the probes) comes from refresh_wall()
  if (boundary_evolves_ || is_water(P_.kind[i])) set_side(i);
}

void Solver::refresh_wall() {
  if (boundary_evolves_) return;
  // The wall's state follows the fluid's just computed.
  wall_.update(P_, W_, eos_, g_, p_floor_, threads_);
  const auto& walls = wall_.walls();
  const auto nw = static_cast<std::ptrdiff_t>(walls.size());
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::ptrdiff_t k = 0; k < nw; ++k) set_side(walls[static_cast<std::size_t>(k)]);
}

void Solver::refresh_state() {
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < n; ++i) refresh_particle(i);
  refresh_wall();
}

void Solver::gradients() {
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < n; ++i) grad_sums_[static_cast<std::size_t>(i)] = GradSum{};
  pairs_list_.for_each_pair(P_.x.data(), P_.y.data(), threads_,
                            GradientVisitor(sides_.data(), P_.kind.data(), W_, grad_sums_.data()));
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    grads_[k] = GradientVisitor::solve(grad_sums_[k], kGradMinDet);
  }
}

/// One pass over the pairs with continuity (2a) and pressure (2b) always,
/// and the terms of `Mask`.
template <int Mask>
std::uint64_t Solver::pair_pass(Rates& out) {
  using Shift = std::conditional_t<(Mask & kShiftSums) != 0, ParticleShifting::Sums, NoShiftSums>;
  Shift shift{};
  if constexpr ((Mask & kShiftSums) != 0) shift = {&shifting_, &W_, shift_sums_.data()};
  using Wall = std::conditional_t<(Mask & kMirrorWall) != 0, MirrorWall, SharedWall>;
  Wall wall{};
  if constexpr ((Mask & kMirrorWall) != 0) {
    wall = mirror_wall_;
    wall.nx = P_.nx.data();
    wall.ny = P_.ny.data();
  }
  constexpr bool rec = (Mask & kReconstruct) != 0;
  auto continuity_riemann = [&] {
    if constexpr (rec) return RiemannContinuityLinear{riemann_continuity_};
    else return riemann_continuity_;
  };
  auto dissipation_riemann = [&] {
    if constexpr (rec) return RiemannDissipationLinear{riemann_};
    else return riemann_;
  };
  RatesVisitor v(wall, sides_.data(), P_.kind.data(), W_, out, r2min_.data(), shift, Continuity{},
                 PressureGradient{},
                 term_if<(Mask & kDiffusion) != 0>(diffusion_),
                 term_if<(Mask & kRiemannContinuity) != 0>(continuity_riemann()),
                 term_if<(Mask & kViscosity) != 0>(viscosity_),
                 term_if<(Mask & kRiemann) != 0>(dissipation_riemann()),
                 term_if<(Mask & kLennardJones) != 0>(lennard_jones_));
  if constexpr (rec) v.set_gradients(grads_.data());
  return pairs_list_.for_each_pair(P_.x.data(), P_.y.data(), threads_, v);
}

Real Solver::rates(Rates& out, bool corrector) {
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  const bool sums = corrector && shift_all_;
  // A fluid particle's acceleration starts from gravity's.
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    out[i] = Rate{};
    if (P_.kind[i] == Kind::fluid) out[i].ay = -g_;
    if (sums) shift_sums_[static_cast<std::size_t>(i)] = ShiftSum{};
  }
  if (scene_.sph.riemann_reconstruction) gradients();
  pairs_ += (this->*(sums ? pass_shift_ : pass_))(out);
  if (corrector) return std::numeric_limits<Real>::infinity();  // its step is never used
  const Real h = W_.h();
  const Real cdt = scene_.fluid.c0 * (1. + scene_.sph.xi / 4.);
  Real dt = std::numeric_limits<Real>::max();
#pragma omp parallel for schedule(static) reduction(min : dt) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!evolves(P_.kind[i])) continue;
    const Real speed = std::sqrt(P_.u[i] * P_.u[i] + P_.v[i] * P_.v[i]);
    // eq. (7): dt = CFL min_i h / (c0 (1 + xi/4) + |v_i| + zeta_i), zeta_i = h max_j ... (8)
    dt = std::min(dt, h / (cdt + speed + h * out[i].zeta));
  }
  return scene_.sph.cfl * dt;
}

const Rates& Solver::compute_rates_now() {
  rebuild();
  refresh_state();
  rates(rates_);
  return rates_;
}

std::uint64_t Solver::rate_pass(bool with_shift_sums) {
  const std::uint64_t before = pairs_;
  rates(rates_, with_shift_sums);
  return pairs_ - before;
}

Real Solver::nearest_pair() const {
  Real r2 = std::numeric_limits<Real>::infinity();
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
#pragma omp parallel for schedule(static) reduction(min : r2) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < n; ++i) r2 = std::min(r2, r2min_[i]);
  return std::sqrt(r2);
}

void Solver::fail(std::size_t i, const std::string& what) const {
  throw Blowup("step " + std::to_string(steps_) + ", ST " + number(t_, 6) + " s: particle " +
               std::to_string(P_.id[i]) + " at (" + number(P_.x[i], 6) + ", " + number(P_.y[i], 6) +
               ") m: " + what);
}

void Solver::check() const {
  const scene::Scene::Box box = scene_.domain_box();
  const bool box_stops = scene_.checks.escape == scene::Escape::stop;
  if (const auto v = check_state(P_, scene_.checks, scene_.fluid.rho0, scene_.sph.d0,
                                 box_stops ? &box : nullptr, &r2min_, threads_))
    fail(v->index, v->what);
}

void Solver::remove_escaped() {
  const auto out = outside(P_, scene_.domain_box());
  if (out.empty()) return;
  std::vector<std::int32_t> keep;
  keep.reserve(P_.size() - out.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (k < out.size() && out[k] == static_cast<std::int32_t>(i)) ++k;
    else keep.push_back(static_cast<std::int32_t>(i));
  }
  for (const std::int32_t i : out) {
    const Real m = P_.mass[i];
    removed_energy_ += m * (0.5 * (P_.u[i] * P_.u[i] + P_.v[i] * P_.v[i]) + g_ * P_.y[i] +
                            eos_.specific_energy(P_.rho[i]));
  }
  P_.permute(keep, scratch_, threads_);
  removed_ += static_cast<long>(out.size());
  rebuild();
  refresh_state();
}

void Solver::shift(Real dt) {
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  const ShiftSum* sums = shift_sums_.data();
  const bool tension_only = !shift_all_;
  // By default only particles in tension: the tensile instability lives
  // there, and the compression of the impact front is left as the scheme
  // makes it; [sph] shifting_scope = "all" moves every fluid particle.
  const auto shifted = [&](std::ptrdiff_t i) { return P_.kind[i] == Kind::fluid && !(tension_only && P_.p[i] >= 0.); };
  if (tension_only) {
    // The sums of the particles in tension, gathered from all their
    // neighbours at the step's end (the cell list still holds every particle
    // within 2h: none has moved past half the skin since it was built); no
    // other particle's sums are formed.
    const Real support = W_.support();
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads_)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (!shifted(i)) continue;
      ParticleShifting::Gatherer g(shifting_, W_, sides_.data(), sides_[static_cast<std::size_t>(i)]);
      cells_.for_each_near(P_.x[i], P_.y[i], support, static_cast<std::int32_t>(i), P_.x, P_.y,
                           [&](std::int32_t j, Real rx, Real ry, Real r2) {
                             if (r2 != 0.) g.add(j, rx, ry, r2);
                           });
      shift_sums_[static_cast<std::size_t>(i)] = g.sum();
    }
  } else {
    // The sums come from the corrector's rate pass (the predicted state).
    // near a free surface: a free-surface particle within the kernel's reach
    std::fill(near_surface_.begin(), near_surface_.end(), std::uint8_t{0});
    pairs_list_.for_each_pair(P_.x.data(), P_.y.data(), threads_,
                              NearSurface(sums, P_.kind.data(), shifting_.surface_divr, near_surface_.data()));
  }
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!shifted(i)) continue;
    Real dx, dy;
    const bool near = tension_only ? shifting_.near_by_divr(sums[i]) : near_surface_[static_cast<std::size_t>(i)] != 0;
    shifting_.shift(sums[i], near, dt, dx, dy);
    // the density at the new position, to first order
    const Real drho = dx * sums[i].rx + dy * sums[i].ry;
    P_.log_rho[i] += std::log1p(drho / P_.rho[i]);
    P_.x[i] += dx;
    P_.y[i] = opt_.periodic.y ? opt_.periodic.wrap_once(P_.y[i] + dy) : P_.y[i] + dy;
    refresh_particle(i);  // the others' state is as the corrector left it
  }
  refresh_wall();  // the wall's state at the new positions
}

Real Solver::step(Real t_target) {
  if (scene_.checks.escape == scene::Escape::remove) remove_escaped();
  if (inflow_.feed(P_, eos_)) {  // buffer particles past x = 0 joined the fluid
    rebuild();
    refresh_state();
  }
  if (opt_.reorder_every > 0 && steps_ - last_rebuild_ >= opt_.reorder_every) {
    rebuild();
    refresh_state();
  }
  auto plan = [&] {
    const Real dt_cfl = rates(rates_);  // rates at n
    if (!(dt_cfl >= dt_floor_) || !std::isfinite(dt_cfl)) {
      // The particle that sets the step: the largest zeta among the fluid.
      std::size_t worst = 0;
      for (std::size_t i = 0; i < P_.size(); ++i)
        if (P_.kind[i] == Kind::fluid && rates_[i].zeta > rates_[worst].zeta) worst = i;
      fail(worst, "time step " + number(dt_cfl, 4) + " s below " + number(scene_.checks.dt_min) +
                      " of the initial estimate " + number(scene_.sph_dt_estimate(), 4) +
                      " s ([checks] dt_min); this particle sets it");
    }
    const Landing l = landing_step(dt_cfl, t_target - t_);
    if (!(l.dt > 0.)) throw std::runtime_error("step: target time is not ahead of the current time");
    return l;
  };
  Landing l = plan();
  if (stale_after(l.dt)) {  // the predicted state would need pairs the list lacks
    rebuild();
    refresh_state();
    l = plan();
  }
  integrator_.predict(P_, rates_, l.dt);
  inflow_.advance(P_, l.dt, threads_);  // at its imposed speed: where it will be at the step's end
  refresh_state();
  rates(predicted_, true);  // rates at the predicted state (and the shifting's sums)
  integrator_.correct(P_, rates_, predicted_, l.dt);
  refresh_state();
  if (scene_.physics.shifting) shift(l.dt);
  check();
  t_ = l.lands ? t_target : t_ + l.dt;
  dt_ = l.dt;
  ++steps_;
  return l.dt;
}

}  // namespace impact::sph

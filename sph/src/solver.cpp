/// \file solver.cpp
/// \brief The pair loop, the boundary treatments and the predictor-corrector.
#include "impact/sph/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace impact::sph {

SolverConfig SolverConfig::from(const scene::Scene& s) {
  SolverConfig c;
  c.d0 = s.sph.d0;
  c.h = s.h();
  c.rho0 = s.fluid.rho0;
  c.c0 = s.fluid.c0;
  c.gamma = s.fluid.gamma;
  c.nu = s.fluid.nu;
  c.g = s.fluid.g;
  c.xi = s.sph.xi;
  c.diffusion_hydrostatic = s.sph.diffusion_hydrostatic;
  c.cfl = s.sph.cfl;
  c.gravity = s.physics.gravity;
  c.viscosity = s.physics.viscosity;
  c.density_diffusion = s.physics.density_diffusion;
  c.lennard_jones = s.physics.lennard_jones;
  c.lj_D = s.sph.lj_D;
  c.lj_p1 = s.sph.lj_p1;
  c.lj_p2 = s.sph.lj_p2;
  c.boundary = s.sph.boundary;
  c.front = s.sph.front;
  c.riemann_eta = s.sph.riemann_eta;
  c.threads = s.sph.threads;
  return c;
}

namespace {
int threads_of(const SolverConfig& c) { return c.threads > 0 ? c.threads : omp_get_max_threads(); }

Real ipow(Real b, int e) {
  Real r = 1.;
  for (int k = 0; k < e; ++k) r *= b;
  return r;
}
}  // namespace

Solver::Solver(SolverConfig cfg, Particles particles)
    : cfg_(std::move(cfg)),
      P_(std::move(particles)),
      W_(cfg_.h),
      eos_(cfg_.rho0, cfg_.c0, cfg_.gamma) {
  static constexpr auto table = make_table(std::make_index_sequence<16>{});
  const int mask = (cfg_.viscosity ? 1 : 0) | (cfg_.density_diffusion ? 2 : 0) |
                   (cfg_.lennard_jones ? 4 : 0) | (cfg_.front == scene::Front::riemann ? 8 : 0);
  rates_fn_ = table[static_cast<std::size_t>(mask)];

  const std::size_t n = P_.size();
  evolves_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    evolves_[i] = (P_.kind[i] == Kind::fluid || cfg_.boundary == scene::Boundary::paper) ? 1 : 0;
    if (P_.kind[i] != Kind::fluid) P_.u[i] = P_.v[i] = 0.;
  }
  for (auto* a : {&vol_, &prr_, &dlr_, &ax_, &ay_, &zeta_, &x0_, &y0_, &u0_, &v0_, &lr0_, &dlr0_,
                  &ax0_, &ay0_, &scratch_}) {
    a->assign(n, 0.);
  }
  scratch8_.resize(n);
  scratch32_.resize(n);
  scratchK_.resize(n);
  reorder();
  refresh_state();
}

void Solver::reorder() {
  cells_.build(P_.x, P_.y, W_.support(), cfg_.periodic);
  const auto& perm = cells_.sorted();
  const std::size_t n = P_.size();
  auto permute = [&](std::vector<Real>& a) {
    for (std::size_t k = 0; k < n; ++k) scratch_[k] = a[perm[k]];
    a.swap(scratch_);
  };
  for (auto* a : {&P_.x, &P_.y, &P_.u, &P_.v, &P_.log_rho, &P_.rho, &P_.p, &P_.mass, &P_.nx, &P_.ny}) {
    permute(*a);
  }
  for (std::size_t k = 0; k < n; ++k) scratchK_[k] = P_.kind[perm[k]];
  P_.kind.swap(scratchK_);
  for (std::size_t k = 0; k < n; ++k) scratch8_[k] = evolves_[perm[k]];
  evolves_.swap(scratch8_);
  for (std::size_t k = 0; k < n; ++k) scratch32_[k] = P_.id[perm[k]];
  P_.id.swap(scratch32_);
  // The arrays now follow the cell order: rebuild so that sorted() is the identity.
  cells_.build(P_.x, P_.y, W_.support(), cfg_.periodic);
}

void Solver::refresh_state() {
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  const Real log_rho0 = std::log(cfg_.rho0);
  const Real B = eos_.B();
  const Real gam = cfg_.gamma;
#pragma omp parallel for schedule(static) num_threads(threads_of(cfg_))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!evolves_[i]) continue;
    const Real lr = P_.log_rho[i];
    P_.rho[i] = std::exp(lr);
    P_.p[i] = B * (std::exp(gam * (lr - log_rho0)) - 1.);  // eq. (4)
  }
  if (cfg_.boundary == scene::Boundary::adami) adami_boundary();
#pragma omp parallel for schedule(static) num_threads(threads_of(cfg_))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Real r = P_.rho[i];
    vol_[i] = P_.mass[i] / r;
    prr_[i] = P_.p[i] / (r * r);
  }
}

/// Adami, Hu & Adams (2012, JCP 231), eq. (27): the pressure of a wall particle w
/// is the Shepard average of the nearby fluid's pressure plus the hydrostatic
/// head between them, p_w = (sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) /
/// sum_f W_wf (wall at rest), and its density follows from the inverse EOS. The
/// velocity the wall imposes in the continuity and viscous terms is free-slip:
/// the tangential part of the Shepard-averaged fluid velocity (zero normal
/// velocity; zero at corners, whose normal is unset).
void Solver::adami_boundary() {
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  const Real radius = W_.support();
  const Real g = cfg_.gravity ? cfg_.g : 0.;
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads_of(cfg_))
  for (std::ptrdiff_t w = 0; w < n; ++w) {
    if (P_.kind[w] == Kind::fluid) continue;
    Real sw = 0., sp = 0., sh = 0., su = 0., sv = 0.;
    cells_.for_each_near(P_.x[w], P_.y[w], radius, static_cast<std::int32_t>(w), P_.x, P_.y,
                         [&](std::int32_t j, Real, Real dy, Real r2) {
                           if (P_.kind[j] != Kind::fluid) return;
                           const Real Wk = W_.W(std::sqrt(r2));
                           sw += Wk;
                           sp += P_.p[j] * Wk;
                           // g . (x_w - x_f) with g = (0, -g): g (y_f - y_w) = -g dy
                           sh += P_.rho[j] * (-g * dy) * Wk;
                           su += P_.u[j] * Wk;
                           sv += P_.v[j] * Wk;
                         });
    Real pw = 0., uw = 0., vw = 0.;
    if (sw > 0.) {
      pw = (sp + sh) / sw;
      const Real ub = su / sw, vb = sv / sw;
      const Real nxw = P_.nx[w], nyw = P_.ny[w];
      const Real un = ub * nxw + vb * nyw;
      if (nxw != 0. || nyw != 0.) {
        uw = ub - un * nxw;
        vw = vb - un * nyw;
      }
    }
    P_.p[w] = pw;
    P_.rho[w] = eos_.density(pw);
    P_.log_rho[w] = std::log(P_.rho[w]);
    P_.u[w] = uw;
    P_.v[w] = vw;
  }
}

/// The pair sums of eq. (2a)-(2b) for every particle whose density evolves:
///  d(log rho_i)/dt = sum_j V_j (v_i - v_j) . grad_i W_ij                     (2a)
///                  + xi h c0 sum_j V_j psi_ij . grad_i W_ij,
///    psi_ij = 2 (log rho_j - log rho_i) (x_j - x_i) / |x_j - x_i|^2 (Molteni & Colagrossi 2009),
///    with the sign that makes compression raise density (the paper's M = log(1/rho)
///    obeys dM/dt = -div v, so its eq. 2a carries the opposite sign);
///  dv_i/dt = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij             (2b)
///          + sum_j (m_j/rho_ij) 19.6 nu (v_ij . r_ij) / (r_ij^2 + 0.01 h^2) grad_i W_ij (dissipative sign)
///          + Lennard-Jones repulsion from boundary particles closer than d0      (9)
///          [+ Riemann dissipation: - sum_j m_j beta rho_bar c0 dU / (rho_i rho_j) grad_i W_ij,
///             dU = (v_i - v_j) . e_ij > 0 only, beta = min(eta dU / c0, 1); Zhang, Hu &
///             Adams 2017, eq. (19)-(22), with the symmetric pressure term kept];
///  zeta_i = max_j |v_ij . x_ij| / |x_ij|^2                                    (8)
template <bool Visc, bool Diff, bool LJ, bool Riem>
void Solver::rates_impl() {
  const int ncx = cells_.cells_x();
  const int ncells = ncx * cells_.cells_y();
  const Real h = cfg_.h;
  const Real r2max = 4. * h * h;
  const Real diff_k = cfg_.xi * h * cfg_.c0;
  // ry = y_i - y_j, so the hydrostatic difference (log rho_j - log rho_i)_H = (g / c0^2) ry.
  const Real hyd_k = (cfg_.gravity && cfg_.diffusion_hydrostatic) ? -cfg_.g / (cfg_.c0 * cfg_.c0) : 0.;
  const Real visc_k = 19.6 * cfg_.nu;
  const Real eps_h2 = 0.01 * h * h;
  const Real d0 = cfg_.d0;
  const Real d02 = d0 * d0;
  const Real ljD = cfg_.lj_D;
  const int p1 = cfg_.lj_p1, p2 = cfg_.lj_p2;
  const Real c0 = cfg_.c0;
  const Real eta_c0 = cfg_.riemann_eta / cfg_.c0;
  const auto& sorted = cells_.sorted();
  const Real* __restrict X = P_.x.data();
  const Real* __restrict Y = P_.y.data();
  const Real* __restrict U = P_.u.data();
  const Real* __restrict V = P_.v.data();
  const Real* __restrict LR = P_.log_rho.data();
  const Real* __restrict RHO = P_.rho.data();
  const Real* __restrict M = P_.mass.data();
  const Real* __restrict VOL = vol_.data();
  const Real* __restrict PRR = prr_.data();
  const Kind* __restrict K = P_.kind.data();
  std::uint64_t pairs = 0;

#pragma omp parallel for schedule(dynamic, 16) reduction(+ : pairs) num_threads(threads_of(cfg_))
  for (int c = 0; c < ncells; ++c) {
    const std::int32_t kbeg = cells_.start(c), kend = cells_.start(c + 1);
    if (kbeg == kend) continue;
    std::array<CellRef, 9> st;
    const int ns = cells_.stencil(c, st);
    for (std::int32_t k = kbeg; k < kend; ++k) {
      const std::int32_t i = sorted[k];
      if (!evolves_[i]) continue;
      const bool fluid_i = K[i] == Kind::fluid;
      const Real xi = X[i], yi = Y[i], ui = U[i], vi = V[i], lri = LR[i], pri = PRR[i];
      const Real rhoi = RHO[i], inv_rhoi = 1. / rhoi;
      Real dlr = 0., ax = 0., ay = 0., zeta = 0.;
      for (int s = 0; s < ns; ++s) {
        const Real shift = st[s].shift_y;
        const std::int32_t jbeg = cells_.start(st[s].cell), jend = cells_.start(st[s].cell + 1);
        for (std::int32_t kk = jbeg; kk < jend; ++kk) {
          const std::int32_t j = sorted[kk];
          const Real rx = xi - X[j];
          const Real ry = yi - (Y[j] + shift);
          const Real r2 = rx * rx + ry * ry;
          if (r2 >= r2max || r2 == 0.) continue;
          ++pairs;
          const Real r = std::sqrt(r2);
          const Real F = W_.F(r);  // grad_i W_ij = (x_i - x_j) F
          const Real uij = ui - U[j], vij = vi - V[j];
          const Real vdotr = uij * rx + vij * ry;
          const Real Vj = VOL[j];
          // eq. (2a)
          Real drate = Vj * vdotr * F;
          if constexpr (Diff) {
            // psi_ij . grad_i W_ij = -2 (log rho_j - log rho_i) F, less the hydrostatic
            // part -(g / c0^2) (y_j - y_i) when asked (Antuono et al. 2012).
            const Real dlog = (LR[j] - lri) - hyd_k * ry;
            drate += diff_k * Vj * (-2. * dlog) * F;
          }
          dlr += drate;
          // eq. (8)
          zeta = std::max(zeta, std::abs(vdotr) / r2);
          if (!fluid_i) continue;
          // eq. (2b)
          Real coef = -M[j] * (pri + PRR[j]);
          if constexpr (Riem) {
            // dU = (v_i - v_j) . e_ij, e_ij from i to j; compression only. Branch-free:
            // m_j (rho_i + rho_j) / (2 rho_i rho_j) = (m_j / rho_i + V_j) / 2.
            const Real dU = std::max(-vdotr / r, 0.);
            const Real beta = std::min(eta_c0 * dU, 1.);
            coef -= 0.5 * beta * c0 * dU * (M[j] * inv_rhoi + Vj);
          }
          // The paper's V_j taken as m_j / rho_bar_ij: equal at uniform density, and
          // symmetric in i, j so that the pair forces conserve momentum.
          if constexpr (Visc) coef += 2. * M[j] / (rhoi + RHO[j]) * visc_k * vdotr / (r2 + eps_h2);
          ax += coef * F * rx;
          ay += coef * F * ry;
          if constexpr (LJ) {
            // eq. (9), an acceleration: D ((d0/r)^p1 - (d0/r)^p2) x_ij / r^2 for r < d0
            if (K[j] != Kind::fluid && r2 < d02) {
              const Real q = d0 / r;
              const Real f = ljD * (ipow(q, p1) - ipow(q, p2)) / r2;
              ax += f * rx;
              ay += f * ry;
            }
          }
        }
      }
      dlr_[i] = dlr;
      ax_[i] = ax;
      ay_[i] = ay;
      zeta_[i] = zeta;
    }
  }
  pairs_ += pairs;
}

Real Solver::rates() {
  (this->*rates_fn_)();
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  const Real g = cfg_.gravity ? cfg_.g : 0.;
  const Real h = cfg_.h;
  const Real cdt = cfg_.c0 * (1. + cfg_.xi / 4.);
  Real dt = std::numeric_limits<Real>::max();
#pragma omp parallel for schedule(static) reduction(min : dt) num_threads(threads_of(cfg_))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!evolves_[i]) continue;
    if (P_.kind[i] == Kind::fluid) ay_[i] -= g;
    const Real speed = std::sqrt(P_.u[i] * P_.u[i] + P_.v[i] * P_.v[i]);
    // eq. (7): dt = CFL min_i h / (c0 (1 + xi/4) + |v_i| + zeta_i), zeta_i = h max_j ... (8)
    dt = std::min(dt, h / (cdt + speed + h * zeta_[i]));
  }
  return cfg_.cfl * dt;
}

void Solver::compute_rates_now() {
  cells_.build(P_.x, P_.y, W_.support(), cfg_.periodic);
  refresh_state();
  rates();
}

/// The second-order predictor-corrector of eq. (5):
///  predictor  M* = M^n + dt N^n,  v* = v^n + dt a^n,  x* = x^n + dt v^n + dt^2/2 a^n;
///  corrector  M^{n+1} = M^n + dt (N^n + N*)/2,  v^{n+1} = v^n + dt (a^n + a*)/2,
///             x^{n+1} = x*;
/// M is evolved as log(rho). Boundary particles do not move; with the paper's
/// boundary their density is integrated like the fluid's.
Real Solver::step(Real t_target) {
  if (steps_ > 0 && cfg_.reorder_every > 0 && steps_ % cfg_.reorder_every == 0) {
    reorder();
    refresh_state();
  }
  const Real dt_cfl = rates();  // rates at n
  if (!(dt_cfl > 1e-9 * cfg_.h / cfg_.c0) || !std::isfinite(dt_cfl)) {
    throw std::runtime_error("time step collapsed to " + std::to_string(dt_cfl) + " s at step " +
                             std::to_string(steps_) + ", ST " + std::to_string(t_) + " s");
  }
  const Real remaining = t_target - t_;
  Real dt = dt_cfl;
  bool lands = false;
  if (remaining <= dt_cfl) {
    dt = remaining;
    lands = true;
  } else if (remaining < 2. * dt_cfl) {
    dt = 0.5 * remaining;  // two even steps rather than one full and one tiny
  }
  if (!(dt > 0.)) throw std::runtime_error("step: target time is not ahead of the current time");

  dlr_.swap(dlr0_);
  ax_.swap(ax0_);
  ay_.swap(ay0_);
  const auto n = static_cast<std::ptrdiff_t>(P_.size());
  const bool per = cfg_.periodic.y;
  const Real ylo = cfg_.periodic.y_lo, L = cfg_.periodic.period();
  // Predictor.
#pragma omp parallel for schedule(static) num_threads(threads_of(cfg_))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!evolves_[i]) continue;
    lr0_[i] = P_.log_rho[i];
    P_.log_rho[i] += dt * dlr0_[i];
    if (P_.kind[i] != Kind::fluid) continue;
    x0_[i] = P_.x[i];
    y0_[i] = P_.y[i];
    u0_[i] = P_.u[i];
    v0_[i] = P_.v[i];
    P_.x[i] += dt * P_.u[i] + 0.5 * dt * dt * ax0_[i];
    P_.y[i] += dt * P_.v[i] + 0.5 * dt * dt * ay0_[i];
    if (per) {
      if (P_.y[i] < ylo) P_.y[i] += L;
      else if (P_.y[i] >= ylo + L) P_.y[i] -= L;
    }
    P_.u[i] += dt * ax0_[i];
    P_.v[i] += dt * ay0_[i];
  }
  cells_.build(P_.x, P_.y, W_.support(), cfg_.periodic);
  refresh_state();
  rates();  // rates at the predicted state
  // Corrector.
#pragma omp parallel for schedule(static) num_threads(threads_of(cfg_))
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!evolves_[i]) continue;
    P_.log_rho[i] = lr0_[i] + 0.5 * dt * (dlr0_[i] + dlr_[i]);
    if (P_.kind[i] != Kind::fluid) continue;
    P_.u[i] = u0_[i] + 0.5 * dt * (ax0_[i] + ax_[i]);
    P_.v[i] = v0_[i] + 0.5 * dt * (ay0_[i] + ay_[i]);
  }
  refresh_state();
  t_ = lands ? t_target : t_ + dt;
  dt_ = dt;
  ++steps_;
  return dt;
}

ProbeReading Solver::probe(Real px, Real py) const {
  Real sw = 0., sp = 0.;
  cells_.for_each_near(px, py, W_.support(), -1, P_.x, P_.y,
                       [&](std::int32_t j, Real, Real, Real r2) {
                         if (P_.kind[j] != Kind::fluid) return;
                         const Real w = W_.W(std::sqrt(r2)) * vol_[j];
                         sw += w;
                         sp += w * P_.p[j];
                       });
  return {sw > 0. ? sp / sw : std::numeric_limits<Real>::quiet_NaN(), sw};
}

FieldPeak Solver::field_peak() const {
  FieldPeak f;
  f.p = std::numeric_limits<Real>::lowest();
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (P_.kind[i] == Kind::fluid && P_.p[i] > f.p) f = {P_.p[i], P_.x[i], P_.y[i]};
  }
  return f;
}

Energy Solver::energy() const {
  Energy e;
  const Real g = cfg_.gravity ? cfg_.g : 0.;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (P_.kind[i] != Kind::fluid) continue;
    const Real m = P_.mass[i];
    e.kinetic += 0.5 * m * (P_.u[i] * P_.u[i] + P_.v[i] * P_.v[i]);
    e.potential += m * g * P_.y[i];
    e.elastic += m * eos_.specific_energy(P_.rho[i]);
  }
  return e;
}

Vec2 Solver::momentum() const {
  Vec2 m = Vec2::Zero();
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (P_.kind[i] != Kind::fluid) continue;
    m += P_.mass[i] * Vec2(P_.u[i], P_.v[i]);
  }
  return m;
}

bool Solver::finite() const {
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (P_.kind[i] != Kind::fluid) continue;
    if (!std::isfinite(P_.x[i] + P_.y[i] + P_.u[i] + P_.v[i] + P_.log_rho[i] + P_.p[i])) return false;
  }
  return true;
}

}  // namespace impact::sph

/// \file derived.cpp
/// \brief The scene's names of its choices and the values derived from it.
#include "impact/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace impact::scene {

const char* to_string(Boundary b) noexcept {
  switch (b) {
    case Boundary::paper: return "paper";
    case Boundary::adami: return "adami";
    case Boundary::riemann: return "riemann";
  }
  return "?";
}

const char* to_string(TimeScheme t) noexcept {
  switch (t) {
    case TimeScheme::euler: return "Euler";
    case TimeScheme::crank_nicolson: return "CrankNicolson";
  }
  return "?";
}

const char* to_string(Front f) noexcept {
  switch (f) {
    case Front::none: return "none";
    case Front::riemann: return "riemann";
  }
  return "?";
}

const char* to_string(SmoothingKernel k) noexcept {
  switch (k) {
    case SmoothingKernel::cubic_spline: return "cubic_spline";
    case SmoothingKernel::wendland: return "wendland";
  }
  return "?";
}

const char* to_string(ShiftingScope sc) noexcept {
  switch (sc) {
    case ShiftingScope::tension: return "tension";
    case ShiftingScope::all: return "all";
  }
  return "?";
}

const char* to_string(BackEnd b) noexcept {
  switch (b) {
    case BackEnd::open: return "open";
    case BackEnd::wall: return "wall";
  }
  return "?";
}

const char* to_string(Escape e) noexcept {
  switch (e) {
    case Escape::stop: return "stop";
    case Escape::remove: return "remove";
  }
  return "?";
}

const char* to_string(ExperimentName e) noexcept {
  switch (e) {
    case ExperimentName::none: return "none";
    case ExperimentName::martin_moyce: return "martin-moyce";
    case ExperimentName::lobovsky: return "lobovsky";
  }
  return "?";
}

Scene::Box Scene::domain_box() const noexcept {
  const double t = boundary_layers() * sph.d0;
  return {-geometry.L, geometry.L + t, -t, 2. * geometry.height};
}

double Scene::hydrostatic(double y) const noexcept {
  return physics.gravity && y < geometry.h0 ? fluid.rho0 * fluid.g * (geometry.h0 - y) : 0.;
}

double Scene::froude() const noexcept {
  return geometry.v0 / std::sqrt(fluid.g * geometry.h0);
}
double Scene::pressure_floor() const noexcept {
  return physics.pressure_floor ? fluid.p_vapour - fluid.p_atm : -std::numeric_limits<double>::infinity();
}

int Scene::fluid_nx() const noexcept {
  return static_cast<int>(std::lround(geometry.water_length() / sph.d0));
}
int Scene::fluid_ny() const noexcept {
  return static_cast<int>(std::lround(geometry.h0 / sph.d0));
}
int Scene::boundary_layers() const noexcept {
  // Particles of layer k sit at (k + 1/2) d0 behind the face; the kernel of a
  // fluid particle at d0/2 in front reaches 2h past it.
  return static_cast<int>(std::ceil(2. * sph.h_over_d0 - 1e-12));
}
int Scene::inflow_layers() const noexcept { return physics.inflow ? boundary_layers() : 0; }
std::size_t Scene::sph_particle_count() const noexcept {
  const std::size_t nl = static_cast<std::size_t>(boundary_layers());
  const std::size_t nx = static_cast<std::size_t>(fluid_nx());
  const std::size_t ny = static_cast<std::size_t>(fluid_ny());
  const std::size_t nb = static_cast<std::size_t>(inflow_layers());
  const std::size_t bed = static_cast<std::size_t>(std::lround(geometry.L / sph.d0));
  const std::size_t wall = static_cast<std::size_t>(std::lround(geometry.height / sph.d0));
  // Fluid, the inflow buffer, the bed under them (behind x = 0 too at an
  // open back end), corner, wall up to the top; a tank's back wall and its corner.
  const std::size_t ends = geometry.tank() ? 2 : 1, behind = geometry.tank() ? 0 : nl;
  return (nx + nb) * ny + nl * (bed + nb + behind) + ends * (nl * nl + nl * wall);
}
std::size_t Scene::sph_inflow_count() const noexcept {
  if (!physics.inflow) return 0;
  const double columns = geometry.v0 * run.end_time / sph.d0;
  return static_cast<std::size_t>(std::ceil(columns) + 1.) * static_cast<std::size_t>(fluid_ny());
}

double Scene::sph_dt_estimate() const noexcept {
  return sph.cfl * h() / (fluid.c0 * (1. + sph.xi / 4.) + geometry.v0);
}
double Scene::foam_dt() const noexcept {
  return foam.dt > 0. ? foam.dt : 0.3 * foam.cell / fluid.c0;
}

}  // namespace impact::scene

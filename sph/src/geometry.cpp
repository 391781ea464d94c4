/// \file geometry.cpp
#include "impact/sph/geometry.hpp"

#include <cmath>

#include "impact/sph/inflow.hpp"

namespace impact::sph {

namespace {
int cells(Real a, Real b, Real d0) { return static_cast<int>(std::lround((b - a) / d0)); }
}  // namespace

void add_fluid_block(Particles& P, Real x0, Real x1, Real y0, Real y1, Real d0, Real u, Real v,
                     const Tait& eos, const std::function<Real(Real)>& p_of_y) {
  const int nx = cells(x0, x1, d0), ny = cells(y0, y1, d0);
  for (int j = 0; j < ny; ++j) {
    const Real y = y0 + (j + 0.5) * d0;
    const Real rho = eos.density(p_of_y(y));
    for (int i = 0; i < nx; ++i) {
      const Real x = x0 + (i + 0.5) * d0;
      // Each particle carries the mass of its lattice cell at its initial density.
      P.add(Kind::fluid, x, y, u, v, rho, rho * d0 * d0);
    }
  }
}

void add_boundary_block(Particles& P, Kind k, Real x0, Real x1, Real y0, Real y1, Real d0,
                        Real rho0, Real nx, Real ny, const Tait& eos,
                        const std::function<Real(Real)>& p_of_y) {
  const int ni = cells(x0, x1, d0), nj = cells(y0, y1, d0);
  for (int j = 0; j < nj; ++j) {
    const Real y = y0 + (j + 0.5) * d0;
    const Real rho = eos.density(p_of_y(y));
    for (int i = 0; i < ni; ++i) {
      P.add(k, x0 + (i + 0.5) * d0, y, 0., 0., rho, rho0 * d0 * d0, nx, ny);
    }
  }
}

Particles build_impact(const scene::Scene& s) {
  const Real d0 = s.sph.d0, h0 = s.geometry.h0, L = s.geometry.L;
  const Real rho0 = s.fluid.rho0;
  const Tait eos(rho0, s.fluid.c0, s.fluid.gamma);
  const int nl = s.boundary_layers();
  const Real t = nl * d0;  // boundary thickness
  const Real top = s.geometry.height;
  const auto hydro = [&s](Real y) { return s.hydrostatic(y); };

  Particles P;
  P.reserve(s.sph_particle_count());
  add_fluid_block(P, 0., s.geometry.water_length(), 0., h0, d0, s.geometry.v0, 0., eos, hydro);
  // The inflow buffer behind x = 0 ([physics] inflow).
  const InflowBuffer inflow(s);
  inflow.populate(P, eos);
  if (s.geometry.tank()) {
    // A tank's back wall (face x = 0) up to the top, and its corner below the bed.
    add_boundary_block(P, Kind::bed, 0., L, -t, 0., d0, rho0, 0., 1., eos, hydro);
    add_boundary_block(P, Kind::wall, -t, 0., -t, 0., d0, rho0, 0., 0., eos, hydro);
    add_boundary_block(P, Kind::wall, -t, 0., 0., top, d0, rho0, 1., 0., eos, hydro);
  } else {
    // Bed under the water and the buffer, extended behind them by the boundary thickness.
    const Real back = s.inflow_layers() * d0 + t;
    add_boundary_block(P, Kind::bed, -back, L, -t, 0., d0, rho0, 0., 1., eos, hydro);
  }
  // Corner (below the bed face, behind the wall face): part of the wall, no normal.
  add_boundary_block(P, Kind::wall, L, L + t, -t, 0., d0, rho0, 0., 0., eos, hydro);
  // Wall up to the top of the Eulerian domain.
  add_boundary_block(P, Kind::wall, L, L + t, 0., top, d0, rho0, -1., 0., eos, hydro);
  return P;
}

}  // namespace impact::sph

/// \file geometry.hpp
/// \brief Particle set-ups: the impact scene, and the blocks tests build from.
#pragma once

#include <functional>

#include "impact/scene/scene.hpp"
#include "impact/sph/eos.hpp"
#include "impact/sph/particles.hpp"

namespace impact::sph {

/// \brief Fluid on a d0 lattice filling [x0, x1] x [y0, y1] (centres at half
///        spacings), velocity (u, v), density from the pressure p(y).
void add_fluid_block(Particles& P, Real x0, Real x1, Real y0, Real y1, Real d0, Real u, Real v,
                     const Tait& eos, const std::function<Real(Real)>& p_of_y);

/// \brief Boundary particles on a d0 lattice filling [x0, x1] x [y0, y1].
void add_boundary_block(Particles& P, Kind k, Real x0, Real x1, Real y0, Real y1, Real d0,
                        Real rho0, Real nx, Real ny, const Tait& eos,
                        const std::function<Real(Real)>& p_of_y);

/// \brief The impact scene (SPEC section 1): water 0 <= x <= column (L unless
///        set), 0 <= y <= h0 moving at (+v0, 0) with hydrostatic density; a
///        bed (face y = 0) and a wall (face x = L, up to [geometry] height) of
///        boundary_layers() rows of fixed particles; the corner belongs to the
///        wall; back end free, or with [physics] inflow the inflow buffer
///        behind x = 0 (the bed runs under it), or with [geometry] back =
///        "wall" a second wall with its face at x = 0 (a tank).
[[nodiscard]] Particles build_impact(const scene::Scene& s);

}  // namespace impact::sph

/// \file adami_wall.hpp
/// \brief The wall of Adami, Hu & Adams (2012, JCP 231): boundary particles
///        take the pressure of the nearby fluid plus the hydrostatic head, and a
///        free-slip velocity.
#pragma once

#include "impact/sph/cell_list.hpp"
#include "impact/sph/eos.hpp"
#include "impact/sph/kernel.hpp"
#include "impact/sph/particles.hpp"

namespace impact::sph {

/// \brief Sets the state of every boundary particle w from the fluid around it,
///        Adami et al. eq. (27) for a wall at rest:
///          p_w = (sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
///        rho_w from the inverse of the EOS; the velocity the wall shows in the
///        continuity and viscous terms is the tangential part of the Shepard
///        average of the fluid's (free slip; zero at corners, which have no
///        normal). A boundary particle with no fluid near it reads p = 0, v = 0.
/// `g` is the gravity magnitude along -y (0 without gravity); `cells` must be
/// built from the particles' current positions.
void adami_wall_state(Particles& P, const CellList& cells, const CubicSpline& W, const Tait& eos,
                      Real g, int threads);

}  // namespace impact::sph

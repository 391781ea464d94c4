/// \file observables.hpp
/// \brief What is measured of the particles (SPEC section 4): probe
///        pressure, the field peak, energy and momentum.
#pragma once

#include <cstdint>
#include <vector>

#include "impact/sph/cell_list.hpp"
#include "impact/sph/eos.hpp"
#include "impact/sph/kernel.hpp"
#include "impact/sph/particles.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Field maximum of the fluid pressure and where it sits.
struct FieldPeak {
  Real p = 0., x = 0., y = 0.;
};

/// \brief Energy of the fluid per unit width [J/m].
struct Energy {
  Real kinetic = 0., potential = 0., elastic = 0.;
  [[nodiscard]] Real total() const noexcept { return kinetic + potential + elastic; }
};

/// \brief Shepard-normalised kernel interpolation of fluid pressure at a point.
struct ProbeReading {
  Real p = 0.;           ///< sum W V p / sum W V (NaN when the kernel sum is zero)
  Real kernel_sum = 0.;  ///< sum W V over fluid particles
};

/// \brief Pressure at (px, py) from the fluid particles only; `cells` must be
///        built from the particles' current positions.
[[nodiscard]] ProbeReading probe(const Particles& P, const CellList& cells, const Kernel& W,
                                 Real px, Real py);
/// \brief The largest fluid pressure and its position.
[[nodiscard]] FieldPeak field_peak(const Particles& P);
/// \brief Kinetic, potential (g along -y, 0 without gravity) and elastic energy of the fluid.
[[nodiscard]] Energy energy(const Particles& P, const Tait& eos, Real g);
/// \brief Total momentum of the fluid [kg m/s per m].
[[nodiscard]] Vec2 momentum(const Particles& P);
/// \brief Run-up: the top (y + band / 2) of the highest fluid particle within
///        `band` (d0) of the wall face x = L (x >= L - band) [m]; 0 when none is.
[[nodiscard]] Real runup(const Particles& P, Real L, Real band);
/// \brief Run-up of the layer at least two particle spacings thick: the top
///        ((k + 1) d0) of the highest row k (d0 <= ... k d0 <= y < (k + 1) d0)
///        that holds fluid both within d0 of the wall face (x >= L - d0) and
///        in the next d0 out (L - 2 d0 <= x < L - d0) [m]; 0 when none does.
///        A film one particle thick does not count, as a layer one cell
///        thick does not count in the Eulerian solver's measure.
///        `rows` is scratch (reused between calls, grown as the water climbs).
[[nodiscard]] Real runup_thick(const Particles& P, Real L, Real d0, std::vector<std::uint8_t>& rows);
/// \brief Area of the fluid at or below the pressure `p_floor` (the
///        cavitation floor), sum of m / rho [m2 per m].
[[nodiscard]] Real area_at_floor(const Particles& P, Real p_floor);
/// \brief Water depth at x [m]: sum_i V_i w(x_i - x) over the fluid, w the 1D
///        cubic B-spline of smoothing length h (unit integral) — the fluid
///        volume per width around x, i.e. the integral of the water fraction
///        over the column, as an Eulerian gauge has it.
[[nodiscard]] Real depth_at(const Particles& P, Real x, Real h);
/// \brief Compressibility of a weakly compressible run: the largest Mach
///        number |v| / c0 and the largest |rho / rho0 - 1| of the fluid.
struct Compressibility {
  Real mach = 0.;
  Real drho = 0.;
};
[[nodiscard]] Compressibility compressibility(const Particles& P, Real c0, Real rho0);

}  // namespace impact::sph

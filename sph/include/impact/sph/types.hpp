/// \file types.hpp
/// \brief Scalar and vector aliases used across the SPH room.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace impact::sph {

using Real = double;
using Vec2 = Eigen::Matrix<Real, 2, 1>;

/// What the pair pass computes in: the pair sides, the pair's geometry, the
/// kernel's gradient and the terms. Positions, the state and the rates'
/// sums stay in Real. float with the build option IMPACT_SPH_PAIR_FLOAT
/// (docs/performance.md has what it costs in accuracy and saves in time).
#ifdef IMPACT_SPH_PAIR_FLOAT
using PairReal = float;
#else
using PairReal = double;
#endif

/// Particle kinds. Boundary particles never move; the inflow buffer moves at v0.
enum class Kind : std::uint8_t {
  fluid = 0,
  wall = 1,    ///< a vertical wall (the one the water hits, face x = L; a tank's back wall, face x = 0), corners included
  bed = 2,     ///< the flat bed (face at y = 0)
  inflow = 3,  ///< the inflow buffer behind x = 0: water of imposed state, moving at v0
};

/// Water that a fluid particle interacts with as water: the fluid, and the
/// inflow buffer (whose state is imposed, not evolved).
[[nodiscard]] constexpr bool is_water(Kind k) noexcept { return k == Kind::fluid || k == Kind::inflow; }

}  // namespace impact::sph

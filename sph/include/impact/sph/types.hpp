/// \file types.hpp
/// \brief Scalar and vector aliases used across the SPH room.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace impact::sph {

using Real = double;
using Vec2 = Eigen::Matrix<Real, 2, 1>;

/// Particle kinds. Boundary particles never move.
enum class Kind : std::uint8_t {
  fluid = 0,
  wall = 1,    ///< the vertical wall (face at x = L), corner included
  bed = 2,     ///< the flat bed (face at y = 0)
};

}  // namespace impact::sph

/// \file checks.hpp
/// \brief The checks an SPH run passes at every step, from the scene's
///        [checks] table: a state it must not go on from stops it, naming the
///        check, the step, the ST, the particle and where it is.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "impact/scene/scene.hpp"
#include "impact/sph/particles.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief The first particle (by index) that fails a check, and why.
struct Violation {
  std::string what;       ///< e.g. "density 1.31 rho0 outside [0.8, 1.25] rho0"
  std::size_t index = 0;  ///< index in the particle arrays
};

/// \brief Raised by `Solver::step` when a check fails.
class Blowup : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief In one pass: finite state, the density band and (when `box` is
///        given) the domain box over the fluid particles, and (when `r2min`
///        is given) no two particles closer than `c.pair_min` d0, r2min[i]
///        being the squared distance from particle i to its nearest neighbour
///        among the pairs visited from i.
[[nodiscard]] std::optional<Violation> check_state(const Particles& P, const scene::Checks& c, Real rho0,
                                                   Real d0, const scene::Scene::Box* box,
                                                   const std::vector<Real>* r2min, int threads);

/// \brief Fluid particles outside the box, by index.
[[nodiscard]] std::vector<std::int32_t> outside(const Particles& P, const scene::Scene::Box& box);

}  // namespace impact::sph

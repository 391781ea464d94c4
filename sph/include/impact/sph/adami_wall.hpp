/// \file adami_wall.hpp
/// \brief The wall of Adami, Hu & Adams (2012, JCP 231): boundary particles
///        take the pressure of the nearby fluid plus the hydrostatic head, and a
///        free-slip velocity.
#pragma once

#include <cstdint>
#include <vector>

#include "impact/sph/cell_list.hpp"
#include "impact/sph/eos.hpp"
#include "impact/sph/kernel.hpp"
#include "impact/sph/particles.hpp"

namespace impact::sph {

/// \brief The boundary particles and the fluid particles near each of them.
class AdamiWall {
 public:
  /// \brief List, for every boundary particle, the fluid particles closer
  ///        than `radius` (the kernel support plus a skin); `cells` must be
  ///        built from the current positions with cells at least `radius`
  ///        wide. Valid while no fluid particle moves more than the skin.
  void build(const Particles& P, const CellList& cells, Real radius);

  /// \brief Sets the state of every boundary particle w from the listed fluid
  ///        within the kernel's support, Adami et al. eq. (27) for a wall at rest:
  ///          p_w = (sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
  ///        rho_w from the inverse of the EOS; the velocity the wall shows in
  ///        the continuity and viscous terms is the tangential part of the
  ///        Shepard average of the fluid's (free slip; zero at corners, which
  ///        have no normal). With no fluid near it a boundary particle reads
  ///        p = 0, v = 0. `g` is the gravity along -y (0 without gravity);
  ///        p_w is floored at `p_floor` (the cavitation floor, or -inf), so
  ///        that the wall cannot pull on water that leaves it.
  void update(Particles& P, const Kernel& W, const Tait& eos, Real g, Real p_floor, int threads) const;

  /// Indices of the boundary particles.
  [[nodiscard]] const std::vector<std::int32_t>& walls() const noexcept { return walls_; }

 private:
  std::vector<std::int32_t> walls_;
  std::vector<std::int64_t> first_;  // wall k's fluid: fluid_[first_[k] .. first_[k + 1])
  std::vector<std::int32_t> fluid_;
};

}  // namespace impact::sph

/// \file inflow.hpp
/// \brief The inflow buffer of [physics] inflow: a steady supply of water of
///        depth h0 and speed v0 at x = 0 (the open channel of the long term).
///
/// The buffer is inflow_layers() columns of particles behind x = 0 (the
/// kernel's support, so that fluid near x = 0 sees a full neighbourhood),
/// on the d0 lattice, moving at (v0, 0) with the hydrostatic density and
/// pressure of the layer: their state is imposed, never evolved (Tafuni et
/// al. 2018, velocity imposed, density hydrostatic). A buffer particle that
/// crosses x = 0 becomes fluid with that state, and a new buffer particle
/// takes its place one buffer length behind, so the lattice of the supply
/// stays whole. The fluid sees the buffer as water (continuity, pressure,
/// diffusion, viscosity; no wall repulsion).
#pragma once

#include <cstdint>

#include "impact/scene/scene.hpp"
#include "impact/sph/eos.hpp"
#include "impact/sph/particles.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief What the inflow has brought into the fluid so far (per width).
struct InflowTally {
  long particles = 0;   ///< buffer particles turned fluid
  Real mass = 0.;       ///< [kg/m]
  /// Energy brought in [J/m]: the kinetic, potential and elastic energy of
  /// the particles as they cross x = 0, and the flow work done across the
  /// section, v0 times the pressure force of the buffer's rows, over time.
  Real energy = 0.;
};

/// \brief The buffer's rules; the particles live in the solver's store.
class InflowBuffer {
 public:
  InflowBuffer() = default;
  /// The scene gives h0, v0, d0 and the hydrostatic state.
  explicit InflowBuffer(const scene::Scene& s);

  [[nodiscard]] bool on() const noexcept { return on_; }

  /// Add the buffer's particles to a set-up (columns behind x = 0), with the
  /// density of the hydrostatic pressure by `eos`.
  void populate(Particles& P, const Tait& eos) const;

  /// Move the buffer by v0 dt (its imposed motion), counting the flow work.
  void advance(Particles& P, Real dt, int threads);

  /// Turn the buffer particles at x >= 0 into fluid, appending one new buffer
  /// particle for each one buffer length behind it (within the store's
  /// reserved capacity). Returns true when the set of particles changed.
  bool feed(Particles& P, const Tait& eos);

  [[nodiscard]] const InflowTally& tally() const noexcept { return tally_; }

  /// The imposed (hydrostatic) gauge pressure at height y [Pa].
  [[nodiscard]] Real pressure(Real y) const noexcept { return y < h0_ ? rho0_ * g_ * (h0_ - y) : 0.; }

 private:
  bool on_ = false;
  Real d0_ = 0., h0_ = 0., v0_ = 0., length_ = 0.;
  int rows_ = 0, columns_ = 0;
  Real rho0_ = 0., g_ = 0.;
  Real flow_power_ = 0.;  // v0 times the pressure force on the section x = 0 [W/m]  // g_: gravity of the hydrostatic state (0 without it)
  std::uint32_t next_id_ = 0;
  InflowTally tally_;
};

}  // namespace impact::sph

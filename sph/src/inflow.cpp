/// \file inflow.cpp
#include "impact/sph/inflow.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace impact::sph {

InflowBuffer::InflowBuffer(const scene::Scene& s)
    : on_(s.physics.inflow),
      d0_(s.sph.d0),
      h0_(s.geometry.h0),
      v0_(s.geometry.v0),
      rows_(s.fluid_ny()),
      columns_(s.inflow_layers()),
      rho0_(s.fluid.rho0),
      g_(s.physics.gravity ? s.fluid.g : 0.) {
  length_ = columns_ * d0_;
  // The flow work done across x = 0 per unit time: v0 times the pressure
  // force on the section, the buffer's rows of hydrostatic pressure.
  for (int j = 0; j < rows_; ++j) flow_power_ += v0_ * pressure((j + 0.5) * d0_) * d0_;
}

void InflowBuffer::populate(Particles& P, const Tait& eos) const {
  if (!on_) return;
  for (int j = 0; j < rows_; ++j) {
    const Real y = (j + 0.5) * d0_;
    const Real p = pressure(y), rho = eos.density(p);
    for (int i = 0; i < columns_; ++i) {
      // Each particle carries the mass of its lattice cell, as the fluid's.
      P.add(Kind::inflow, -length_ + (i + 0.5) * d0_, y, v0_, 0., rho, rho * d0_ * d0_);
      P.p.back() = p;
    }
  }
}

void InflowBuffer::advance(Particles& P, Real dt, int threads) {
  if (!on_) return;
  tally_.energy += flow_power_ * dt;
  const auto n = static_cast<std::ptrdiff_t>(P.size());
  const Real dx = v0_ * dt;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::inflow) P.x[i] += dx;
  }
}

bool InflowBuffer::feed(Particles& P, const Tait& eos) {
  if (!on_) return false;
  if (next_id_ == 0)
    for (const std::uint32_t id : P.id) next_id_ = std::max(next_id_, id + 1);
  const std::size_t n = P.size();
  bool changed = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::inflow || P.x[i] < 0.) continue;
    // The particle enters: fluid from now on, with the buffer's state.
    P.kind[i] = Kind::fluid;
    tally_.particles += 1;
    tally_.mass += P.mass[i];
    tally_.energy += P.mass[i] * (0.5 * (P.u[i] * P.u[i] + P.v[i] * P.v[i]) + g_ * P.y[i] +
                                  eos.specific_energy(P.rho[i]));
    // Its successor one buffer length behind.
    const Real y = P.y[i], rho = P.rho[i];
    P.add(Kind::inflow, P.x[i] - length_, y, v0_, 0., rho, P.mass[i]);
    P.p.back() = P.p[i];
    P.id.back() = next_id_++;
    changed = true;
  }
  return changed;
}

}  // namespace impact::sph

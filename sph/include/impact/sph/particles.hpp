/// \file particles.hpp
/// \brief The particle store: structure of arrays, one contiguous array per
///        named field. Field names are the HDF5 dataset names too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief All particles, fluid and boundary, as structure of arrays.
///
/// The evolved density variable is log(rho) (the paper's M = log(1/rho) up to
/// sign); rho and p are kept in step with it by the solver.
struct Particles {
  std::vector<Real> x, y;        ///< position [m]
  std::vector<Real> u, v;        ///< velocity [m/s]
  std::vector<Real> log_rho;     ///< log of density
  std::vector<Real> rho;         ///< density [kg/m3]
  std::vector<Real> p;           ///< gauge pressure [Pa]
  std::vector<Real> mass;        ///< [kg per unit width]
  std::vector<Real> nx, ny;      ///< outward wall normal of boundary particles (0 at corners and for fluid)
  std::vector<Kind> kind;
  std::vector<std::uint32_t> id; ///< stable identity across reorders

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }

  void reserve(std::size_t n);
  /// Append one particle.
  void add(Kind k, Real px, Real py, Real pu, Real pv, Real prho, Real pmass, Real pnx = 0.,
           Real pny = 0.);
  [[nodiscard]] std::size_t count(Kind k) const noexcept;
  /// Reorder every array so that particle k becomes order[k] (a shorter
  /// `order` drops the particles it leaves out); `scratch` is reused storage
  /// (no allocation once it has the size); on `threads` OpenMP threads.
  void permute(const std::vector<std::int32_t>& order, Particles& scratch, int threads = 1);
  [[nodiscard]] std::size_t count_fluid() const noexcept { return count(Kind::fluid); }
  [[nodiscard]] std::size_t count_boundary() const noexcept { return size() - count_fluid(); }
};

}  // namespace impact::sph

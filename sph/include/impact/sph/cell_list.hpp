/// \file cell_list.hpp
/// \brief Cell-linked neighbour search: square-ish cells at least 2h wide,
///        particle indices bucketed by cell with a counting sort, optional
///        periodicity in y. A brute-force search exists only to test it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Optional periodic direction of the domain.
struct Periodicity {
  bool y = false;
  Real y_lo = 0.;
  Real y_hi = 0.;
  [[nodiscard]] Real period() const noexcept { return y_hi - y_lo; }
};

/// \brief A neighbour cell of a given cell, with the shift to add to the
///        neighbour's y for periodic images.
struct CellRef {
  std::int32_t cell;
  Real shift_y;
};

class CellList {
 public:
  CellList() = default;

  /// Bucket the points; cells are at least `min_cell` wide. Reuses its storage.
  void build(const std::vector<Real>& x, const std::vector<Real>& y, Real min_cell,
             const Periodicity& per = {});

  [[nodiscard]] int cells_x() const noexcept { return ncx_; }
  [[nodiscard]] int cells_y() const noexcept { return ncy_; }
  [[nodiscard]] Real cell_x() const noexcept { return sx_; }
  [[nodiscard]] Real cell_y() const noexcept { return sy_; }
  [[nodiscard]] int cell_of(Real px, Real py) const noexcept;
  /// First index into `sorted()` for cell c; the cell ends at start(c + 1).
  [[nodiscard]] std::int32_t start(int c) const noexcept { return start_[c]; }
  /// Particle indices ordered by cell.
  [[nodiscard]] const std::vector<std::int32_t>& sorted() const noexcept { return sorted_; }
  /// The up-to-nine cells around cell c (fewer at non-periodic edges).
  [[nodiscard]] int stencil(int c, std::array<CellRef, 9>& out) const noexcept;
  /// Stencil around an arbitrary point (probes); the point may lie outside the grid.
  [[nodiscard]] int stencil_at(Real px, Real py, std::array<CellRef, 9>& out) const noexcept;

  /// Calls f(j, dx, dy, r2) for each j within `radius` of (px, py), j != skip.
  template <class F>
  void for_each_near(Real px, Real py, Real radius, std::int32_t skip,
                     const std::vector<Real>& x, const std::vector<Real>& y, F&& f) const {
    std::array<CellRef, 9> st;
    const int n = stencil_at(px, py, st);
    const Real r2max = radius * radius;
    for (int s = 0; s < n; ++s) {
      const Real sh = st[s].shift_y;
      for (std::int32_t k = start_[st[s].cell]; k < start_[st[s].cell + 1]; ++k) {
        const std::int32_t j = sorted_[k];
        if (j == skip) continue;
        const Real dx = px - x[j];
        const Real dy = py - (y[j] + sh);
        const Real r2 = dx * dx + dy * dy;
        if (r2 < r2max) f(j, dx, dy, r2);
      }
    }
  }

 private:
  /// Cells around (ix, iy); (ix, iy) may lie outside the grid.
  int stencil_ij(int ix, int iy, std::array<CellRef, 9>& out) const noexcept;

  Real x0_ = 0., y0_ = 0., sx_ = 1., sy_ = 1.;
  int ncx_ = 0, ncy_ = 0;
  Periodicity per_;
  std::vector<std::int32_t> start_;
  std::vector<std::int32_t> sorted_;
  std::vector<std::int32_t> cell_;
  std::vector<std::int32_t> next_;
};

/// \brief O(N^2) reference search: all j != i within radius, sorted by index.
[[nodiscard]] std::vector<std::vector<std::int32_t>> brute_force_neighbours(
    const std::vector<Real>& x, const std::vector<Real>& y, Real radius,
    const Periodicity& per = {});

}  // namespace impact::sph

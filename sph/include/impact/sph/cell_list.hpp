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
  /// A y that left the periodic strip by less than one period, put back into it.
  [[nodiscard]] Real wrap_once(Real py) const noexcept {
    if (!y) return py;
    if (py < y_lo) return py + period();
    if (py >= y_hi) return py - period();
    return py;
  }
};

/// \brief A neighbour cell of a given cell, with the shift to add to the
///        neighbour's y for periodic images.
struct CellRef {
  std::int32_t cell;
  Real shift_y;
};

/// \brief Cell list over particle positions, with a neighbour query around a
///        point and a visit of every pair within a radius.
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
  /// Cells are numbered column by column, so that a column's particles are
  /// contiguous once sorted (threads working on different columns then write
  /// to different cache lines).
  [[nodiscard]] int index(int ix, int iy) const noexcept { return ix * ncy_ + iy; }
  [[nodiscard]] const Periodicity& periodicity() const noexcept { return per_; }
  /// First index into `sorted()` for cell c; the cell ends at start(c + 1).
  [[nodiscard]] std::int32_t start(int c) const noexcept { return start_[c]; }
  /// Particle indices ordered by cell.
  [[nodiscard]] const std::vector<std::int32_t>& sorted() const noexcept { return sorted_; }
  /// Stencil around an arbitrary point (probes); the point may lie outside the grid.
  [[nodiscard]] int stencil_at(Real px, Real py, std::array<CellRef, 9>& out) const noexcept;

  /// \brief Visits every unordered pair {i, j} closer than `radius` exactly once.
  ///
  /// Half stencil: a particle meets the later particles of its own cell, the
  /// cell above, and the three cells of the next column; each pair of
  /// particles is then seen from one side only. Columns run in two colours
  /// (even, then odd) on `threads` OpenMP threads: a visit from column c
  /// touches particles of columns c and c + 1 only, so no two visits running
  /// at the same time share a particle and the visitor may write to both.
  /// The visitor provides
  ///   `auto a = v.begin(i)`  state for particle i (kept in registers),
  ///   `v.pair(a, j, rx, ry, r2)`  with (rx, ry) = x_i - x_j (periodic image),
  ///   `v.end(i, a)`  hands i's state back;
  /// `x`, `y` must be the positions the list was built from.
  /// \return the number of pairs visited.
  template <class Visitor>
  std::uint64_t for_each_pair(const Real* x, const Real* y, Real radius, int threads,
                              const Visitor& v) const {
    const Real r2max = radius * radius;
    std::uint64_t pairs = 0;
#pragma omp parallel num_threads(threads) reduction(+ : pairs)
    {
      const Visitor local = v;  // each thread's own copy, kept in registers
      for (int colour = 0; colour < 2; ++colour) {
#pragma omp for schedule(dynamic, 1)
        for (int ix = colour; ix < ncx_; ix += 2) {
          for (int iy = 0; iy < ncy_; ++iy) pairs += visit_cell(ix, iy, x, y, r2max, local);
        }
      }
    }
    return pairs;
  }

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
  /// The forward half of the stencil of cell (ix, iy): the cell above and
  /// the three cells of column ix + 1 (fewer at the grid's edges).
  int forward_stencil(int ix, int iy, std::array<CellRef, 4>& out) const noexcept;

  template <class Visitor>
  std::uint64_t visit_cell(int ix, int iy, const Real* x, const Real* y, Real r2max,
                           const Visitor& v) const {
    const int c = index(ix, iy);
    const std::int32_t kbeg = start_[c], kend = start_[c + 1];
    if (kbeg == kend) return 0;
    std::array<CellRef, 4> st;
    const int ns = forward_stencil(ix, iy, st);
    std::uint64_t pairs = 0;
    for (std::int32_t k = kbeg; k < kend; ++k) {
      const std::int32_t i = sorted_[k];
      const Real xi = x[i], yi = y[i];
      auto a = v.begin(i);
      // The later particles of i's own cell, then the forward cells.
      for (int s = -1; s < ns; ++s) {
        const std::int32_t b = s < 0 ? k + 1 : start_[st[s].cell];
        const std::int32_t e = s < 0 ? kend : start_[st[s].cell + 1];
        const Real yi_s = s < 0 ? yi : yi - st[s].shift_y;
        for (std::int32_t kk = b; kk < e; ++kk) {
          const std::int32_t j = sorted_[kk];
          const Real rx = xi - x[j], ry = yi_s - y[j];
          const Real r2 = rx * rx + ry * ry;
          if (r2 < r2max) {
            v.pair(a, j, rx, ry, r2);
            ++pairs;
          }
        }
      }
      v.end(i, a);
    }
    return pairs;
  }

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

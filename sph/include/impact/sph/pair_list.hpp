/// \file pair_list.hpp
/// \brief The pairs of a cell list within a radius plus a skin (a Verlet
///        list), kept while no particle has moved more than half the skin, and
///        visited once per pair with the cell list's column colouring.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "impact/sph/cell_list.hpp"
#include "impact/sph/types.hpp"

namespace impact::sph {

/// \brief Half-stencil pair list over particles stored in cell order.
///
/// Built from a cell list whose cells are at least radius + skin wide and
/// whose particle arrays are in cell order (`sorted()` is the identity), so
/// that each column of cells holds a contiguous range of particles. It
/// records, for each particle i, the j of the cell list's half stencil within
/// radius + skin; a visit then tests only those against the radius. While
/// every particle stays within skin / 2 of where it was at the build, no pair
/// closer than the radius is missing.
class PairList {
 public:
  /// Build over `cells` (see the class comment) for pairs closer than
  /// radius + skin; with `fluid` given, pairs of two non-fluid particles
  /// (fluid[i] == 0) are left out.
  void build(const CellList& cells, const std::vector<Real>& x, const std::vector<Real>& y,
             Real radius, Real skin, int threads, const std::uint8_t* fluid = nullptr);

  /// Squared distance a particle may move from its build position before the list is stale.
  [[nodiscard]] Real max_move2() const noexcept { return 0.25 * skin_ * skin_; }
  /// Positions at the build.
  [[nodiscard]] const std::vector<Real>& built_x() const noexcept { return xb_; }
  [[nodiscard]] const std::vector<Real>& built_y() const noexcept { return yb_; }
  /// Entries of the list (pairs within radius + skin).
  [[nodiscard]] std::size_t size() const noexcept { return nbr_.size(); }

  /// \brief Visits every pair closer than the radius once, as
  ///        `CellList::for_each_pair` does (same visitor, same guarantee that
  ///        concurrent visits share no particle: particle i's list holds j of
  ///        i's column and the next one, and blocks of columns run in two
  ///        colours).
  /// \return the number of pairs visited.
  template <class Visitor>
  std::uint64_t for_each_pair(const Real* x, const Real* y, int threads, const Visitor& v) const {
    const bool per = per_.y;
    const Real L = per_.period();
    std::uint64_t pairs = 0;
#pragma omp parallel num_threads(threads) reduction(+ : pairs)
    {
      const Visitor local = v;
      // Blocks of whole columns in two colours (even blocks, then odd): a
      // block writes to its own columns and the first column of the next.
      // Their bounds do not depend on the thread count, so neither does the
      // order of any particle's sums. Each thread takes a contiguous run of
      // each colour's blocks, of about equal entries: the particles whose
      // sums it writes are then, but for the runs' ends, those that the
      // particle loops (static schedule, in index order) give the same
      // thread, and their cache lines stay on one core.
      const int nblocks = static_cast<int>(block_col_.size()) - 1;
      for (int colour = 0; colour < 2; ++colour) {
#pragma omp for schedule(static)
        for (int b = colour; b < nblocks; b += 2) {
          const int c0 = block_col_[b], c1 = block_col_[b + 1];
          for (std::int32_t i = col_start_[c0]; i < col_start_[c1]; ++i) {
            const Real xi = x[i], yi = y[i];
            auto a = local.begin(i);
            for (std::int64_t k = first_[i]; k < first_[i + 1]; ++k) {
              const std::int32_t j = nbr_[k];
              const Real rx = xi - x[j];
              Real ry = yi - y[j];
              if (per) ry -= L * std::round(ry / L);
              const Real r2 = rx * rx + ry * ry;
              if (r2 < r2max_) {
                local.pair(a, j, rx, ry, r2);
                ++pairs;
              }
            }
            local.end(i, a);
          }
        }
      }
    }
    return pairs;
  }

 private:
  static constexpr int kBlocks = 64;  // column blocks per pass (32 per colour)
  Real r2max_ = 0.;
  Real skin_ = 0.;
  Periodicity per_;
  std::vector<std::int32_t> col_start_;  // first particle of each column of cells, and the end
  std::vector<std::int32_t> block_col_;  // first column of each block, and the end
  std::vector<std::int64_t> first_;      // i's entries are nbr_[first_[i] .. first_[i + 1])
  std::vector<std::int32_t> nbr_;
  std::vector<Real> xb_, yb_;
};

}  // namespace impact::sph

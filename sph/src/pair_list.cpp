/// \file pair_list.cpp
#include "impact/sph/pair_list.hpp"

#include <stdexcept>

namespace impact::sph {

namespace {

/// Counts i's entries.
struct Counter {
  std::int64_t* count;
  [[nodiscard]] std::int64_t begin(std::int32_t) const noexcept { return 0; }
  void pair(std::int64_t& n, std::int32_t, Real, Real, Real) const noexcept { ++n; }
  void end(std::int32_t i, std::int64_t n) const noexcept { count[i + 1] = n; }
};

/// Writes i's entries from first[i] on.
struct Filler {
  const std::int64_t* first;
  std::int32_t* nbr;
  [[nodiscard]] std::int64_t begin(std::int32_t i) const noexcept { return first[i]; }
  void pair(std::int64_t& k, std::int32_t j, Real, Real, Real) const noexcept { nbr[k++] = j; }
  void end(std::int32_t, std::int64_t) const noexcept {}
};

}  // namespace

void PairList::build(const CellList& cells, const std::vector<Real>& x, const std::vector<Real>& y,
                     Real radius, Real skin, int threads) {
  const std::size_t n = x.size();
  const auto& sorted = cells.sorted();
  for (std::size_t k = 0; k < n; ++k) {
    if (sorted[k] != static_cast<std::int32_t>(k)) {
      throw std::logic_error("pair list: the particle arrays are not in cell order");
    }
  }
  r2max_ = radius * radius;
  skin_ = skin;
  per_ = cells.periodicity();
  const int ncx = cells.cells_x();
  col_start_.resize(static_cast<std::size_t>(ncx) + 1);
  for (int ix = 0; ix <= ncx; ++ix) col_start_[ix] = cells.start(cells.index(ix, 0));
  first_.assign(n + 1, 0);
  cells.for_each_pair(x.data(), y.data(), radius + skin, threads, Counter{first_.data()});
  for (std::size_t i = 0; i < n; ++i) first_[i + 1] += first_[i];
  nbr_.resize(static_cast<std::size_t>(first_[n]));
  cells.for_each_pair(x.data(), y.data(), radius + skin, threads, Filler{first_.data(), nbr_.data()});
  xb_ = x;
  yb_ = y;
}

}  // namespace impact::sph

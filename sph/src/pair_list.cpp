/// \file pair_list.cpp
#include "impact/sph/pair_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace impact::sph {

namespace {

/// The state of particle i while its pairs are listed.
struct Cursor {
  std::int64_t k;
  bool keep_all;  // i is fluid (or no filter): every pair of i is kept
};

/// Counts i's entries.
struct Counter {
  std::int64_t* count;
  const std::uint8_t* fluid;
  [[nodiscard]] Cursor begin(std::int32_t i) const noexcept { return {0, !fluid || fluid[i]}; }
  void pair(Cursor& c, std::int32_t j, Real, Real, Real) const noexcept {
    c.k += (c.keep_all || fluid[j]) ? 1 : 0;
  }
  void end(std::int32_t i, const Cursor& c) const noexcept { count[i + 1] = c.k; }
};

/// Writes i's entries from first[i] on.
struct Filler {
  const std::int64_t* first;
  std::int32_t* nbr;
  const std::uint8_t* fluid;
  [[nodiscard]] Cursor begin(std::int32_t i) const noexcept { return {first[i], !fluid || fluid[i]}; }
  void pair(Cursor& c, std::int32_t j, Real, Real, Real) const noexcept {
    if (c.keep_all || fluid[j]) nbr[c.k++] = j;
  }
  void end(std::int32_t, const Cursor&) const noexcept {}
};

}  // namespace

void PairList::build(const CellList& cells, const std::vector<Real>& x, const std::vector<Real>& y,
                     Real radius, Real skin, int threads, const std::uint8_t* fluid) {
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
  cells.for_each_pair(x.data(), y.data(), radius + skin, threads, Counter{first_.data(), fluid});
  for (std::size_t i = 0; i < n; ++i) first_[i + 1] += first_[i];
  nbr_.resize(static_cast<std::size_t>(first_[n]));
  cells.for_each_pair(x.data(), y.data(), radius + skin, threads, Filler{first_.data(), nbr_.data(), fluid});
  // Blocks of at least one column each, of about equal entries (the pass's work).
  const int nblocks = std::max(1, std::min(ncx / 2, kBlocks));
  block_col_.resize(static_cast<std::size_t>(nblocks) + 1);
  block_col_[0] = 0;
  block_col_[static_cast<std::size_t>(nblocks)] = ncx;
  const auto entries = static_cast<double>(first_[n]);
  for (int b = 1; b < nblocks; ++b) {
    const auto target = static_cast<std::int64_t>(entries * b / nblocks);
    const int last = ncx - (nblocks - b);  // a column left for each block after this one
    int c = block_col_[static_cast<std::size_t>(b) - 1] + 1;
    while (c < last && first_[col_start_[c]] < target) ++c;
    block_col_[static_cast<std::size_t>(b)] = c;
  }
  xb_ = x;
  yb_ = y;
}

}  // namespace impact::sph

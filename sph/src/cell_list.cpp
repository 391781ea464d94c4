/// \file cell_list.cpp
#include "impact/sph/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace impact::sph {

namespace {
Real wrap(Real y, const Periodicity& per) {
  const Real L = per.period();
  Real r = std::fmod(y - per.y_lo, L);
  if (r < 0.) r += L;
  return per.y_lo + r;
}
}  // namespace

void CellList::build(const std::vector<Real>& x, const std::vector<Real>& y, Real min_cell,
                     const Periodicity& per) {
  const std::size_t n = x.size();
  per_ = per;
  Real xmin = std::numeric_limits<Real>::max(), xmax = std::numeric_limits<Real>::lowest();
  Real ymin = xmin, ymax = xmax;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, x[i]);
    xmax = std::max(xmax, x[i]);
    ymin = std::min(ymin, y[i]);
    ymax = std::max(ymax, y[i]);
  }
  if (n == 0) xmin = xmax = ymin = ymax = 0.;
  if (!std::isfinite(xmin + xmax + ymin + ymax)) {
    throw std::runtime_error("cell list: non-finite particle position");
  }
  // The grid's size is checked before it is converted to int.
  const double nx_real = (xmax - xmin) / min_cell + 1.;
  const double ny_real = per.y ? per.period() / min_cell : (ymax - ymin) / min_cell + 1.;
  if (!(nx_real * ny_real <= 2e8)) {
    throw std::runtime_error("cell list: particles spread over " + std::to_string(xmax - xmin) + " x " +
                             std::to_string(ymax - ymin) + " m need more than 2e8 cells of " +
                             std::to_string(min_cell) + " m (a particle has escaped?)");
  }
  sx_ = min_cell;
  x0_ = xmin;
  ncx_ = static_cast<int>((xmax - xmin) / sx_) + 1;
  if (per.y) {
    ncy_ = static_cast<int>(std::floor(per.period() / min_cell));
    if (ncy_ < 3) {
      throw std::runtime_error("cell list: the periodic direction needs at least 3 cells of 2h, has " +
                               std::to_string(ncy_));
    }
    sy_ = per.period() / ncy_;
    y0_ = per.y_lo;
  } else {
    sy_ = min_cell;
    y0_ = ymin;
    ncy_ = static_cast<int>((ymax - ymin) / sy_) + 1;
  }
  const std::size_t ncells = static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(ncy_);
  if (ncells > 200'000'000) throw std::runtime_error("cell list: domain too large for the cell grid");
  start_.assign(ncells + 1, 0);
  cell_.resize(n);
  sorted_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = cell_of(x[i], y[i]);
    cell_[i] = c;
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
  // Stable fill: keeps index order inside each cell.
  next_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[next_[cell_[i]]++] = static_cast<std::int32_t>(i);
}

int CellList::cell_of(Real px, Real py) const noexcept {
  if (per_.y) py = wrap(py, per_);
  int ix = static_cast<int>(std::floor((px - x0_) / sx_));
  int iy = static_cast<int>(std::floor((py - y0_) / sy_));
  ix = std::clamp(ix, 0, ncx_ - 1);
  iy = std::clamp(iy, 0, ncy_ - 1);
  return index(ix, iy);
}


int CellList::stencil_at(Real px, Real py, std::array<CellRef, 9>& out) const noexcept {
  if (ncx_ == 0) return 0;
  if (per_.y) py = wrap(py, per_);
  return stencil_ij(static_cast<int>(std::floor((px - x0_) / sx_)),
                    static_cast<int>(std::floor((py - y0_) / sy_)), out);
}

int CellList::stencil_ij(int ix, int iy, std::array<CellRef, 9>& out) const noexcept {
  int n = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    int jy = iy + dy;
    Real shift = 0.;
    if (per_.y) {
      if (jy < 0) { jy += ncy_; shift = -per_.period(); }
      else if (jy >= ncy_) { jy -= ncy_; shift = per_.period(); }
    } else if (jy < 0 || jy >= ncy_) {
      continue;
    }
    for (int dx = -1; dx <= 1; ++dx) {
      const int jx = ix + dx;
      if (jx < 0 || jx >= ncx_) continue;
      out[n++] = {index(jx, jy), shift};
    }
  }
  return n;
}

int CellList::forward_stencil(int ix, int iy, std::array<CellRef, 4>& out) const noexcept {
  int n = 0;
  auto add = [&](int jx, int jy) {
    if (jx < 0 || jx >= ncx_) return;
    Real shift = 0.;
    if (per_.y) {
      if (jy < 0) { jy += ncy_; shift = -per_.period(); }
      else if (jy >= ncy_) { jy -= ncy_; shift = per_.period(); }
    } else if (jy < 0 || jy >= ncy_) {
      return;
    }
    out[n++] = {index(jx, jy), shift};
  };
  add(ix, iy + 1);
  add(ix + 1, iy - 1);
  add(ix + 1, iy);
  add(ix + 1, iy + 1);
  return n;
}

std::vector<std::vector<std::int32_t>> brute_force_neighbours(const std::vector<Real>& x,
                                                              const std::vector<Real>& y,
                                                              Real radius, const Periodicity& per) {
  const std::size_t n = x.size();
  std::vector<std::vector<std::int32_t>> out(n);
  const Real r2max = radius * radius;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const Real dx = x[i] - x[j];
      Real dy = y[i] - y[j];
      if (per.y) {
        const Real L = per.period();
        dy -= L * std::round(dy / L);
      }
      if (dx * dx + dy * dy < r2max) out[i].push_back(static_cast<std::int32_t>(j));
    }
  }
  return out;
}

}  // namespace impact::sph

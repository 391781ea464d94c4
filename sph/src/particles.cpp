/// \file particles.cpp
#include "impact/sph/particles.hpp"

#include <algorithm>
#include <cmath>

namespace impact::sph {

void Particles::reserve(std::size_t n) {
  for (auto* a : {&x, &y, &u, &v, &log_rho, &rho, &p, &mass, &nx, &ny}) a->reserve(n);
  kind.reserve(n);
  id.reserve(n);
}

void Particles::add(Kind k, Real px, Real py, Real pu, Real pv, Real prho, Real pmass, Real pnx,
                    Real pny) {
  id.push_back(static_cast<std::uint32_t>(size()));
  x.push_back(px);
  y.push_back(py);
  u.push_back(pu);
  v.push_back(pv);
  rho.push_back(prho);
  log_rho.push_back(std::log(prho));
  p.push_back(0.);
  mass.push_back(pmass);
  nx.push_back(pnx);
  ny.push_back(pny);
  kind.push_back(k);
}

void Particles::permute(const std::vector<std::int32_t>& order, Particles& scratch, int threads) {
  const auto m = static_cast<std::ptrdiff_t>(order.size());
  auto apply = [&](auto& a, auto& tmp) {
    tmp.resize(order.size());
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::ptrdiff_t k = 0; k < m; ++k) tmp[k] = a[order[k]];
    a.swap(tmp);
  };
  apply(x, scratch.x);
  apply(y, scratch.y);
  apply(u, scratch.u);
  apply(v, scratch.v);
  apply(log_rho, scratch.log_rho);
  apply(rho, scratch.rho);
  apply(p, scratch.p);
  apply(mass, scratch.mass);
  apply(nx, scratch.nx);
  apply(ny, scratch.ny);
  apply(kind, scratch.kind);
  apply(id, scratch.id);
}

std::size_t Particles::count(Kind k) const noexcept {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace impact::sph

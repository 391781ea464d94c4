/// \file paper.cpp
#include "impact/compare/paper.hpp"

#include <array>
#include <cmath>

namespace impact::compare {

namespace {
constexpr std::array<PaperPanel, 8> kPanels{{
    {700., 3e-4, 5.88e6, 6.5e3, 4.75e6, 1.5e3},
    {700., 5e-4, 6.94e6, 1.1e4, 6.18e6, 2.5e3},
    {1400., 3e-4, 1.38e7, 1.4e4, 1.13e7, 2.9e3},
    {1400., 5e-4, 1.31e7, 2.3e4, 1.04e7, 4.7e3},
    {700., 0.009, 1.48e5, 2.3e4, 1.42e5, 4.9e3},
    {700., 0.010, 1.45e5, 2.4e4, 1.37e5, 5.0e3},
    {1400., 0.009, 1.50e5, 4.7e4, 1.42e5, 9.9e3},
    {1400., 0.010, 1.55e5, 4.7e4, 1.46e5, 9.9e3},
}};

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); }
}  // namespace

std::span<const PaperPanel> paper_panels() noexcept { return kPanels; }

std::optional<PaperPanel> paper_panel(double h0, double v0, double L, double rho0, double c0,
                                      double st) noexcept {
  if (!(close(h0, 0.5) && close(v0, 10.) && close(L, 4.) && close(rho0, 1000.))) return std::nullopt;
  for (const PaperPanel& p : kPanels)
    if (close(p.c0, c0) && close(p.st, st)) return p;
  return std::nullopt;
}

}  // namespace impact::compare

/// \file paper.hpp
/// \brief The published figures the suite is set beside: Pugliese Carratelli,
///        Viccione & Bovolin, Theor. Comput. Fluid Dyn. (2016), Figs. 2-5
///        (p_p, the peak of the pressure field, and the computing time CT of
///        each panel).
#pragma once

#include <optional>
#include <span>

namespace impact::compare {

/// One panel of the paper's pressure-field figures.
struct PaperPanel {
  double c0;         ///< sound speed [m/s]
  double st;         ///< simulated time from impact [s]
  double sph_pa;     ///< SPH peak field pressure [Pa]
  double sph_ct;     ///< SPH computing time [s]
  double flow3d_pa;  ///< Flow3D peak field pressure [Pa]
  double flow3d_ct;  ///< Flow3D computing time [s]
};

/// All panels of Figs. 2-5 (very short term at 3e-4 and 5e-4 s, short term at
/// 0.009 and 0.010 s; c0 = 700 and 1400 m/s).
[[nodiscard]] std::span<const PaperPanel> paper_panels() noexcept;

/// The panel for (c0, st), when the paper has one; the scene must be the
/// paper's (h0 = 0.5 m, v0 = 10 m/s, L = 4 m, rho0 = 1000 kg/m3) for it to apply.
[[nodiscard]] std::optional<PaperPanel> paper_panel(double h0, double v0, double L, double rho0,
                                                    double c0, double st) noexcept;

}  // namespace impact::compare

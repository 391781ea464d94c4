/// \file reference.hpp
/// \brief Analytic references for the wall impact (SPEC section 5), each a
///        small function of its own.
#pragma once

#include <vector>

namespace impact::compare {

/// Joukowsky pressure p_J = rho0 c0 v0 (linear acoustics) [Pa].
[[nodiscard]] double joukowsky(double rho0, double c0, double v0) noexcept;

/// \brief The pressure behind the shock that stops a Tait fluid (p = B
///        ((rho/rho0)^gamma - 1), B = rho0 c0^2 / gamma) moving at v0 against a
///        rigid wall: the Rankine-Hugoniot jump, solved exactly. About
///        p_J (1 + (gamma + 1) v0 / (4 c0)).
struct TaitShock {
  double p = 0.;           ///< plateau pressure [Pa]
  double rho = 0.;         ///< density behind the shock [kg/m3]
  double speed = 0.;       ///< shock speed relative to the wall [m/s]
};
[[nodiscard]] TaitShock tait_stopping_shock(double rho0, double c0, double v0, double gamma);

/// \brief The same jump for the linear equation of state rho = rho0 + p / c0^2
///        (OpenFOAM's perfectFluid water): the shock speed s solves
///        s (s + v0) = c0^2, so p = rho0 v0 (v0 + sqrt(v0^2 + 4 c0^2)) / 2,
///        about p_J (1 + v0 / (2 c0)).
[[nodiscard]] TaitShock linear_stopping_shock(double rho0, double c0, double v0);

/// \brief Linear-acoustic wall pressure after the sudden stop of a strip of
///        depth h0 (rigid bed at y = 0, free surface p = 0 at y = h0):
///        p(y, t) = p_J sum_n a_n cos(k_n y) J0(k_n c0 t), k_n = (n + 1/2) pi / h0,
///        a_n = 2 (-1)^n / ((n + 1/2) pi). Valid for t < 2 L / c0 (until the
///        wave reflected from the back end returns). Summed to about 1e-4 of p_J.
[[nodiscard]] double acoustic_wall_pressure(double y, double t, double h0, double c0, double pJ);
/// The same at several heights at once (the Bessel factors are shared).
[[nodiscard]] std::vector<double> acoustic_wall_pressure(const std::vector<double>& ys, double t,
                                                         double h0, double c0, double pJ);
/// Time after which the strip series no longer holds: 2 L / c0 [s].
[[nodiscard]] inline double acoustic_validity(double L, double c0) noexcept { return 2. * L / c0; }

/// \brief Cooker & Peregrine pressure impulse on the wall (incompressible
///        limit): P(y) = rho0 v0 h0 sum_n 2 (-1)^n cos(k_n y) / ((n + 1/2) pi)^2 [Pa s].
[[nodiscard]] double pressure_impulse(double y, double h0, double rho0, double v0);
/// Wall impulse per width, the integral of P over the depth, from the series [N s / m].
[[nodiscard]] double wall_impulse(double h0, double rho0, double v0);
/// \brief The free surface's upward speed just after the sudden stop, at a
///        distance x from the wall (incompressible limit): -(1/rho0) dP/dy at
///        y = h0 of the same problem's P(x, y) = rho0 v0 h0 sum_n 2 (-1)^n
///        cos(k_n y) exp(-k_n x) / ((n + 1/2) pi)^2, summed in closed form:
///        (2 v0 / pi) ln coth(pi x / (4 h0)) [m/s]. It grows without bound as
///        x -> 0: the sheet that leaves the wall's top corner is as fast as the
///        first cell or particle column lets it be.
[[nodiscard]] double impulse_surface_speed(double x, double h0, double v0);

/// \brief Shallow-water bore reflected from the wall: depth h1 behind it
///        solves v0 = (h1 - h0) sqrt(g (h1 + h0) / (2 h1 h0)).
struct Bore {
  double h1 = 0.;            ///< depth behind the bore [m]
  double speed = 0.;         ///< bore speed w = h0 v0 / (h1 - h0) [m/s]
  double wall_pressure = 0.; ///< hydrostatic bed pressure at the wall rho0 g h1 [Pa]
  double wall_force = 0.;    ///< rho0 g h1^2 / 2 [N/m]
};
[[nodiscard]] Bore reflected_bore(double h0, double v0, double g, double rho0);
/// The inverse: the inflow speed that makes a bore of depth h1.
[[nodiscard]] double bore_inflow_speed(double h0, double h1, double g) noexcept;

}  // namespace impact::compare

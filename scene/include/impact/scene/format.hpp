/// \file format.hpp
/// \brief The one way the suite writes a number into text (messages, CSV,
///        OpenFOAM dictionaries): the shortest form with `digits` significant
///        digits ({fmt}).
#pragma once

#include <cmath>
#include <fmt/format.h>
#include <string>

namespace impact {

/// `v` with up to `digits` significant digits ("%.*g"): 0.3, 1e-05, 14000000.
[[nodiscard]] inline std::string number(double v, int digits = 10) { return fmt::format("{:.{}g}", v, digits); }

/// A CSV field: `number(v)`, or empty where there is no value (v not finite).
[[nodiscard]] inline std::string csv_field(double v) { return std::isfinite(v) ? number(v) : std::string(); }

}  // namespace impact

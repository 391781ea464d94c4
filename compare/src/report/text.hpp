/// \file text.hpp
/// \brief How the tables write numbers: a CSV field (empty for no value)
///        and the Markdown tables' percentages, MPa and seconds.
#pragma once

#include "impact/scene/format.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <optional>
#include <string>

namespace impact::compare::text {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A CSV field: empty when there is no value.
inline std::string num(double v) { return csv_field(v); }
inline std::string num(const std::optional<double>& v) { return v ? num(*v) : std::string(); }

/// v formatted by a {fmt} spec.
inline std::string str(fmt::format_string<double> f, double v) { return fmt::vformat(f, fmt::make_format_args(v)); }

inline std::string pct(double rel) { return std::isfinite(rel) ? str("{:+.1f} %", 100. * rel) : "-"; }
inline std::string mpa(double pa) { return std::isfinite(pa) ? str("{:.3f}", pa / 1e6) : "-"; }
inline std::string seconds(const std::optional<double>& s) { return s && std::isfinite(*s) ? str("{:.3g}", *s) : "-"; }

}  // namespace impact::compare::text

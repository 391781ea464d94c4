/// \file text.hpp
/// \brief How the tables write numbers: a CSV field (empty for no value)
///        and the Markdown tables' percentages, MPa and seconds.
#pragma once

#include "impact/scene/format.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

namespace impact::compare::text {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A CSV field: empty when there is no value.
inline std::string num(double v) { return csv_field(v); }
inline std::string num(const std::optional<double>& v) { return v ? num(*v) : std::string(); }

inline std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

inline std::string pct(double rel) { return std::isfinite(rel) ? fmt("%+.1f %%", 100. * rel) : "-"; }
inline std::string mpa(double pa) { return std::isfinite(pa) ? fmt("%.3f", pa / 1e6) : "-"; }
inline std::string seconds(const std::optional<double>& s) { return s && std::isfinite(*s) ? fmt("%.3g", *s) : "-"; }

}  // namespace impact::compare::text

/// \file decisions.cpp
/// \brief What a scene is and what follows from it for every room: the
///        regime, the repeated run, the OpenFOAM case's refusals, the quick run.
#include "impact/scene/format.hpp"
#include "impact/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

namespace impact::scene {

const char* to_string(Regime r) noexcept {
  switch (r) {
    case Regime::acoustic: return "acoustic";
    case Regime::long_term: return "long term";
    case Regime::tank: return "dam break";
  }
  return "?";
}

Regime Scene::regime() const noexcept {
  if (physics.compressible) return Regime::acoustic;
  return geometry.tank() ? Regime::tank : Regime::long_term;
}

bool Scene::reaches_short_term() const noexcept {
  return regime() == Regime::acoustic && run.end_time >= kShortTermTimes[0];
}

std::string Scene::repro_override() const { return "geometry.v0=" + number(kReproFactor * geometry.v0, 10); }

std::string Scene::foam_refusal() const {
  const bool tank = geometry.tank();
  if (physics.compressible && physics.inflow)
    return source + ": [physics] inflow = true: the compressibleInterFoam case has no inlet; an inflow runs with "
                    "interFoam ([physics] compressible = false)";
  if (physics.compressible && tank)
    return source + ": [geometry] back = \"wall\": the compressibleInterFoam case's back end is open; a tank runs "
                    "with interFoam ([physics] compressible = false)";
  if (!physics.compressible && !physics.inflow && !tank)
    return source + ": [physics] compressible = false: the interFoam case is the open channel fed at x = 0 "
                    "([physics] inflow = true) or a tank ([geometry] back = \"wall\")";
  // The mesh: the bed, the still water and the initial column end on cell faces.
  const auto whole = [&](const char* key, double length) -> std::string {
    const double n = length / foam.cell;
    const double r = std::round(n);
    if (r >= 1. && std::abs(n - r) <= 1e-6 * std::max(1., n)) return {};
    return source + ": " + key + " = " + number(length, 12) + ": must be a whole multiple of [foam] cell = " +
           number(foam.cell, 12);
  };
  for (const auto& [key, length] : {std::pair<const char*, double>{"[geometry] L", geometry.L},
                                    {"[geometry] h0", geometry.h0},
                                    {"[geometry] column", geometry.water_length()}})
    if (auto why = whole(key, length); !why.empty()) return why;
  if (physics.compressible || foam_square_top() >= geometry.height * (1. - 1e-12))
    return whole("[geometry] height - h0", air_layer());
  return {};
}

double Scene::foam_square_top() const noexcept {
  const double g = physics.gravity ? fluid.g : 0.;
  return g > 0. ? geometry.h0 + std::max(geometry.h0, geometry.v0 * geometry.v0 / (2. * g))
                : std::numeric_limits<double>::infinity();
}

std::vector<std::string> Scene::quick_overrides() const {
  switch (regime()) {
    case Regime::acoustic: return {"sph.d0=0.02", "foam.cell=0.025", "geometry.height=0.8"};
    case Regime::long_term:
      return {"sph.d0=0.05", "foam.cell=0.05", "run.end_time=0.5", "run.snapshot_times=[0.5]"};
    case Regime::tank: break;
  }
  // The coarsest spacing that divides L, h0 and the column (counted in units
  // of 1e-7 m) and is at most a tenth of the column's width and height.
  constexpr double u = 1e-7;
  const auto units = [](double v) { return static_cast<std::int64_t>(std::llround(v / u)); };
  const std::int64_t g = std::gcd(std::gcd(units(geometry.L), units(geometry.h0)), units(geometry.water_length()));
  const double common = static_cast<double>(g) * u;
  const double most = std::min(geometry.h0, geometry.water_length()) / 10.;
  const double d = common / (std::floor(common / most - 1e-9) + 1.);
  const double end = run.end_time / 2.;
  return {"sph.d0=" + number(d, 10), "foam.cell=" + number(d, 10), "run.end_time=" + number(end, 10),
          "run.snapshot_times=[" + number(end, 10) + "]", "probes.interval=1e-3"};
}

}  // namespace impact::scene

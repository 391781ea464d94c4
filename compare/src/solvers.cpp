/// \file solvers.cpp
#include "impact/compare/solvers.hpp"

#include <array>

namespace impact::compare {

namespace {
constexpr std::array<SolverLabel, 6> kLabels{{
    {"sph", "SPH", "this suite"},
    {"foam", "OpenFOAM", "this suite"},
    {"paper-sph", "SPH", "paper"},
    {"paper-flow3d", "Flow3D", "paper"},
    {"analytic", "Joukowsky p_J", "analytic"},
    {"acoustic", "acoustic series", "analytic"},
}};
}  // namespace

SolverLabel solver_label(const std::string& id) {
  for (const auto& l : kLabels)
    if (id == l.id) return l;
  return {"?", "?", "?"};
}

std::string long_name(const std::string& id) {
  const SolverLabel l = solver_label(id);
  if (l.id[0] == '?') return id;
  return std::string(l.name) + " (" + l.origin + ")";
}

std::string short_name(const std::string& id) {
  const SolverLabel l = solver_label(id);
  if (l.id[0] == '?') return id;
  return std::string(l.origin) == "paper" ? std::string("paper ") + l.name : std::string(l.name);
}

}  // namespace impact::compare

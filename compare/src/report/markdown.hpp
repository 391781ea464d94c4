/// \file markdown.hpp
/// \brief tables.md of a scene (the report's own header).
#pragma once

#include "impact/compare/tables.hpp"

#include <string>

namespace impact::compare {

/// tables.md of an acoustic scene: the very-short, bed-probe, impulse and short-term tables.
[[nodiscard]] std::string markdown(const Inputs& in, const Tables& T);
/// tables.md of a long-term scene or a tank (with the experiment when it has one).
[[nodiscard]] std::string long_term_markdown(const Inputs& in, const Tables& T);

}  // namespace impact::compare

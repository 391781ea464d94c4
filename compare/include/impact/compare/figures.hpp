/// \file figures.hpp
/// \brief The suite's figures, drawn by gnuplot (pngcairo) from data files the
///        comparison writes beside them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "impact/compare/tables.hpp"

namespace impact::compare {

/// \brief Write into dir/figures/: wall_pressure.png (bed and mid-depth wall
///        pressure vs t: SPH, OpenFOAM, acoustic series), field_peak.png
///        (field peak vs t with p_J and the stopping shock of each water), and
///        field_<ST>.png for each snapshot time both runs hold (pressure
///        field, SPH left, OpenFOAM right, one colour scale), with the
///        gnuplot scripts and data that make them. Returns the PNG paths.
///        Throws naming the script and its log when gnuplot fails or is missing.
/// \brief Run gnuplot on a script in its own folder (log beside it, .log);
///        throws naming the script and the log's text when gnuplot fails.
void run_gnuplot(const std::filesystem::path& script);

/// The colour a solver is drawn in, the same in every figure ("sph", "foam", else grey).
[[nodiscard]] const char* solver_colour(const std::string& solver);

std::vector<std::filesystem::path> write_figures(const Inputs& in, const Tables& t,
                                                 const std::filesystem::path& dir);

}  // namespace impact::compare

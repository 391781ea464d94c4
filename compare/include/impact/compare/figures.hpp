/// \file figures.hpp
/// \brief The suite's figures: static gnuplot scripts (compare/gnuplot/) that
///        read the results folder's CSV tables, or data files the comparison
///        writes beside them where no table holds the curve, and take their
///        titles, ranges and curve lists from a parameter file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "impact/compare/tables.hpp"

namespace impact::compare {

/// \brief The words and numbers a static gnuplot script takes, written as
///        gnuplot assignments (NAME.par) that the script loads.
class PlotArgs {
 public:
  /// One line of a list: a data file (relative to the figures folder), its
  /// y column, line width and dash type, colour and key title.
  struct Line {
    std::string file;
    int column = 2;
    double width = 2.;
    int dash = 1;
    std::string colour, title;
  };
  PlotArgs& num(std::string_view name, double v);  ///< %.8g
  PlotArgs& flag(std::string_view name, bool v);   ///< 1 or 0
  PlotArgs& text(std::string_view name, std::string_view v);
  /// `name_n`, and where there is any, the array `name[]`.
  PlotArgs& texts(std::string_view name, const std::vector<std::string>& v);
  PlotArgs& nums(std::string_view name, const std::vector<double>& v);
  /// `prefix_n` and the arrays prefix_file, _col, _lw, _dt, _lc, _t.
  PlotArgs& lines(std::string_view prefix, const std::vector<Line>& c);
  [[nodiscard]] const std::string& str() const { return s_; }

 private:
  std::string s_;
};

/// \brief The path of one of compare's static scripts (compare/gnuplot/).
[[nodiscard]] std::filesystem::path gnuplot_script(std::string_view file);

/// \brief Draw one figure: write dir/NAME.par and run `gnuplot -c SCRIPT
///        NAME.par` in dir (its log dir/NAME.log); throws naming the script
///        and the log's text when the script is missing or gnuplot fails.
void plot(const std::filesystem::path& script, const std::filesystem::path& dir, const std::string& name,
          const PlotArgs& args);

/// The colour a solver is drawn in, the same in every figure ("sph", "foam", else grey).
[[nodiscard]] const char* solver_colour(const std::string& solver);

/// \brief Write into dir/figures/: wall_pressure.png (bed and mid-depth wall
///        pressure vs t: SPH, OpenFOAM, acoustic series), field_peak.png
///        (field peak vs t with p_J and the stopping shock of each water),
///        short_term.png, and field_<ST>.png for each snapshot time the runs
///        hold; for a long-term scene long_term.png, energy.png,
///        flow_<ST>.png and the experiment's figures (front.png and
///        residual_height.png, or sensors.png). Returns the PNG paths.
///        Throws naming the script and its log when gnuplot fails or is missing.
std::vector<std::filesystem::path> write_figures(const Inputs& in, const Tables& t,
                                                 const std::filesystem::path& dir);

}  // namespace impact::compare

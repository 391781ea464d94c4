/// \file test_figures.cpp
/// \brief The figures' static scripts take their parameters as compare
///        writes them: every word and number reaches gnuplot unchanged,
///        quotes included, and a script that fails or is missing is named.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "impact/compare/figures.hpp"
#include "impact/compare/tables.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using impact::compare::PlotArgs;

namespace {

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

using impact::test::read_text;

}  // namespace

TEST(Figures, EveryParameterReachesTheScriptAsWritten) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path d = impact::test::temp_dir("figures-args");
  // A script that prints back what it was given.
  impact::compare::write_file(d / "echo.gp",
                              "load ARG1\nset print 'echo.txt'\nprint fig_title\nprint sprintf('%.10g %d', pJ, paper)\n"
                              "print sprintf('%d %d %s %d %.3g %d %s %s', line_n, |line_file|, line_file[2], line_col[2], "
                              "line_lw[2], line_dt[2], line_lc[2], line_t[2])\n"
                              "print sprintf('%d %s %.4g', panel_n, panel[2], half[3])\nprint sprintf('%d', none_n)\n");
  const PlotArgs args = PlotArgs()
                            .text("fig_title", "the bore theory's loss: 'quoted'")
                            .num("pJ", 14e6 / 3.)
                            .flag("paper", true)
                            .lines("line", {{"../a.csv", 2, 2., 1, "#1f77b4", "SPH"},
                                            {"data/b c.dat", 7, 1.5, 2, "#333333", "acoustic, y = 0.25 m"}})
                            .texts("panel", {"sph", "OpenFOAM's"})
                            .nums("half", {0.01, 0.0125, 1e-3 / 3.})
                            .texts("none", {});
  impact::compare::plot(d / "echo.gp", d, "echo", args);
  std::istringstream out(read_text(d / "echo.txt"));
  std::string line;
  std::getline(out, line);
  EXPECT_EQ(line, "the bore theory's loss: 'quoted'");
  std::getline(out, line);
  EXPECT_EQ(line, "4666666.7 1");  // written to 8 significant digits
  std::getline(out, line);
  EXPECT_EQ(line, "2 2 data/b c.dat 7 1.5 2 #333333 acoustic, y = 0.25 m");
  std::getline(out, line);
  EXPECT_EQ(line, "2 OpenFOAM's 0.0003333");
  std::getline(out, line);
  EXPECT_EQ(line, "0");  // an empty list is its count alone: gnuplot has no empty array
  // The parameter file begins with the command that redraws the figure.
  EXPECT_EQ(read_text(d / "echo.par").rfind("# cd " + d.string() + " && gnuplot -c " + (d / "echo.gp").string() + " echo.par", 0),
            0u);
  fs::remove_all(d);
}

TEST(Figures, AFailingScriptIsNamedWithItsLog) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path d = impact::test::temp_dir("figures-fail");
  impact::compare::write_file(d / "bad.gp", "load ARG1\nplot for [k=1:curve_n] curve_file[k] u 1:2\n");
  try {
    impact::compare::plot(d / "bad.gp", d, "bad", PlotArgs().num("x", 1.));
    FAIL() << "a script reading an undefined parameter drew a figure";
  } catch (const std::runtime_error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find((d / "bad.gp").string()), std::string::npos) << w;
    EXPECT_NE(w.find((d / "bad.log").string()), std::string::npos) << w;
    EXPECT_NE(w.find("curve_n"), std::string::npos) << w;  // gnuplot's own message, from the log
  }
  fs::remove_all(d);
}

TEST(Figures, AMissingScriptIsRefusedByName) {
  const fs::path d = impact::test::temp_dir("figures-missing");
  try {
    impact::compare::plot(d / "nowhere.gp", d, "nowhere", PlotArgs());
    FAIL() << "a missing script was run";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((d / "nowhere.gp").string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(d / "nowhere.par"));
  fs::remove_all(d);
}

TEST(Figures, EveryScriptTheReportDrawsWithIsInTheSourceTree) {
  for (const char* s : {"wall_pressure.gp", "field_peak.gp", "short_term.gp", "field.gp", "long_term.gp", "energy.gp",
                        "flow.gp", "front.gp", "residual_height.gp", "sensors.gp"})
    EXPECT_TRUE(fs::is_regular_file(impact::compare::gnuplot_script(s))) << impact::compare::gnuplot_script(s);
}

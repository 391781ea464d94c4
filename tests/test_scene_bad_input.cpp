/// \file test_scene_bad_input.cpp
/// \brief A table of bad scene files: each is refused with a SceneError that
///        names the file, the key (or line) and what was wrong, never a crash;
///        the paper scene with one edit stands for each kind of mistake.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "impact/scene/scene.hpp"

using impact::scene::SceneError;

namespace {

std::string paper_text() {
  std::ifstream in(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c1400.toml");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// `s` with its first `from` replaced by `to`.
std::string edit(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) return "<< '" + from + "' not in the scene text >>";
  return s.replace(p, from.size(), to);
}

/// The paper scene with its first `from` replaced by `to`.
std::string edit(const std::string& from, const std::string& to) {
  std::string s = paper_text();
  const auto p = s.find(from);
  if (p == std::string::npos) return "<< '" + from + "' not in the paper scene >>";
  return s.replace(p, from.size(), to);
}

struct Bad {
  const char* name;
  std::string text;
  const char* message;  ///< what the error must contain
};

std::vector<Bad> table() {
  const std::string p = paper_text();
  return {
      {"empty", "", "[geometry]: missing (required table)"},
      {"only a comment", "# nothing here\n", "[geometry]: missing"},
      {"truncated mid-table", p.substr(0, p.find("[fluid]") + 12), "TOML syntax error"},
      {"binary", std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10), "TOML syntax error"},
      {"not TOML", "h0 == 0.5\n", "TOML syntax error"},
      {"duplicate key", edit("v0 = 10.0", "v0 = 10.0\nv0 = 5.0"), "TOML syntax error"},
      {"duplicate table", p + "\n[geometry]\nh0 = 1.0\n", "TOML syntax error"},
      {"unknown table", p + "\n[solver]\nx = 1\n", "[solver]: unknown table"},
      {"unknown key", edit("[sph]\n", "[sph]\nspacing = 0.01\n"), "[sph] spacing: unknown key"},
      {"missing h0", edit("h0 = 0.50", ""), "[geometry] h0: missing"},
      {"missing c0", edit("c0    = 1400.0", ""), "[fluid] c0: missing"},
      {"missing end_time", edit("end_time       = 1.0e-2", ""), "[run] end_time: missing"},
      {"missing probes", edit("heights  = [", "height_list = ["), "[probes] heights: missing"},
      {"string for a number", edit("v0 = 10.0", "v0 = \"ten\""), "[geometry] v0: must be a number"},
      {"number for a bool", edit("gravity           = true", "gravity = 1"), "[physics] gravity: must be true or false"},
      {"real for an integer", edit("lj_p1     = 12", "lj_p1 = 12.5"), "[sph] lj_p1: must be an integer"},
      {"number for a string", edit("boundary  = \"adami\"", "boundary = 2"), "[sph] boundary: must be a string"},
      {"table for an array", edit("snapshot_times = [3.0e-4, 5.0e-4, 1.0e-3, 9.0e-3, 1.0e-2]", "snapshot_times = 3e-4"),
       "[run] snapshot_times: must be an array of numbers"},
      {"nan", edit("v0 = 10.0", "v0 = nan"), "[geometry] v0 = nan: out of range"},
      {"inf", edit("c0    = 1400.0", "c0 = inf"), "[fluid] c0 = inf: out of range"},
      {"negative depth", edit("h0 = 0.50", "h0 = -0.5"), "[geometry] h0 = -0.5: out of range"},
      {"zero length", edit("L  = 4.00", "L = 0.0"), "[geometry] L = 0: out of range"},
      {"zero spacing", edit("d0        = 0.005", "d0 = 0.0"), "[sph] d0 = 0: out of range"},
      {"spacing as deep as the water", edit("d0        = 0.005", "d0 = 0.5"), "[sph] d0 = 0.5: out of range"},
      {"lattice does not fit", edit("d0        = 0.005", "d0 = 0.003"), "must be a whole multiple of [sph] d0"},
      {"domain lower than the water", edit("height = 1.00", "height = 0.4"), "[geometry] height = 0.4: out of range"},
      {"sound speed below 2 v0", edit("c0    = 1400.0", "c0 = 19.0"), "[fluid] c0 = 19: must be at least 2 v0"},
      {"cfl zero", edit("cfl       = 0.25", "cfl = 0.0"), "[sph] cfl = 0: out of range"},
      {"cfl above two", edit("cfl       = 0.25", "cfl = 2.5"), "[sph] cfl = 2.5: out of range"},
      {"gamma below one", edit("gamma = 7.0", "gamma = 0.5"), "[fluid] gamma = 0.5: out of range"},
      {"negative threads", edit("[sph]\n", "[sph]\nthreads = -2\n"), "[sph] threads = -2: out of range"},
      {"eta negative", edit("riemann_eta = 1000.0", "riemann_eta = -1.0"), "[sph] riemann_eta = -1: out of range"},
      {"Lennard-Jones exponents", edit("lj_p2     = 6", "lj_p2 = 14"), "need 1 <= lj_p2 < lj_p1 <= 24"},
      {"unknown boundary", edit("boundary  = \"adami\"", "boundary = \"mirror\""), "allowed \"paper\" or \"adami\""},
      {"unknown front", edit("front     = \"riemann\"", "front = \"shock\""), "allowed \"none\" or \"riemann\""},
      {"number for the Riemann continuity switch", edit("front     = \"riemann\"", "front = \"riemann\"\nriemann_continuity = 1"),
       "[sph] riemann_continuity: must be true or false"},
      {"string for the reconstruction switch", edit("front     = \"riemann\"", "front = \"riemann\"\nriemann_reconstruction = \"linear\""),
       "[sph] riemann_reconstruction: must be true or false"},
      {"reconstruction without a Riemann term", edit("front     = \"riemann\"", "front = \"none\"\nriemann_reconstruction = true"),
       "[sph] riemann_reconstruction: selects nothing without front = \"riemann\" or riemann_continuity = true"},
      {"unknown wall, the Riemann one listed", edit("boundary  = \"adami\"", "boundary = \"ghost\""),
       "[sph] boundary = \"ghost\": allowed \"paper\" or \"adami\" or \"riemann\""},
      {"snapshot after the end", edit("[3.0e-4, 5.0e-4, 1.0e-3, 9.0e-3, 1.0e-2]", "[3.0e-4, 2.0e-2]"), "[run] snapshot_times = 0.02: out of range"},
      {"snapshots out of order", edit("[3.0e-4, 5.0e-4, 1.0e-3, 9.0e-3, 1.0e-2]", "[5.0e-4, 3.0e-4]"), "must be in increasing order"},
      {"probe above the domain", edit("heights  = [0.01,", "heights  = [1.5,"), "[probes] heights = 1.5: out of range"},
      {"probe below the bed", edit("heights  = [0.01,", "heights  = [-0.01,"), "[probes] heights = -0.01: out of range"},
      {"no probes", edit("heights  = [0.01, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.49, 0.55]", "heights = []"),
       "[probes] heights: must list at least one height"},
      {"sampling longer than the run", edit("interval = 5.0e-6", "interval = 1.0"), "[probes] interval = 1: out of range"},
      {"cell too coarse", edit("cell      = 0.01", "cell = 0.3"), "[foam] cell = 0.3: out of range"},
      {"ramp too long", edit("wall_ramp_cells = 0", "wall_ramp_cells = 50"), "[foam] wall_ramp_cells = 50: out of range"},
      {"negative pressure tolerance", edit("wall_ramp_cells = 0", "wall_ramp_cells = 0\np_tolerance = -1e-6"), "[foam] p_tolerance = -1e-06: out of range"},
      {"too many correctors", edit("wall_ramp_cells = 0", "wall_ramp_cells = 0\ncorrectors = 11"), "[foam] correctors = 11: out of range"},
      {"unknown time scheme", edit("wall_ramp_cells = 0", "wall_ramp_cells = 0\nddt = \"backward\""), "[foam] ddt = \"backward\": allowed \"Euler\" or \"CrankNicolson\""},
      {"inflow on the paper's boundary", edit(edit("inflow            = false", "inflow = true"), "boundary  = \"adami\"", "boundary = \"paper\""),
       "[physics] inflow = true: needs [sph] boundary = \"adami\""},
      {"a floor in incompressible flow", edit("inflow            = false", "inflow = false\ncompressible = false"),
       "[physics] pressure_floor = true with compressible = false"},
      {"adaptive step in a compressible scene", edit("wall_ramp_cells = 0", "wall_ramp_cells = 0\ncourant = 0.5"), "[foam] courant: is interFoam's adaptive step"},
      {"shifting scope without shifting", edit(edit("shifting          = true", "shifting = false"), "front     = \"riemann\"", "front = \"riemann\"\nshifting_scope = \"all\""),
       "[sph] shifting_scope: selects nothing without [physics] shifting = true"},
      {"unknown kernel", edit("h_over_d0 = 1.3", "h_over_d0 = 1.3\nkernel = \"gauss\""), "allowed \"cubic_spline\" or \"wendland\""},
      {"unknown shifting scope", edit("front     = \"riemann\"", "front = \"riemann\"\nshifting_scope = \"surface\""), "allowed \"tension\" or \"all\""},
      {"column longer than the bed", edit("L  = 4.00", "L  = 4.00\ncolumn = 5.0"), "[geometry] column = 5: out of range"},
      {"empty column", edit("L  = 4.00", "L  = 4.00\ncolumn = 0.0"), "[geometry] column = 0: out of range"},
      {"column off the lattice", edit("L  = 4.00", "L  = 4.00\ncolumn = 1.0025"),
       "[geometry] column = 1.0025: must be a whole multiple of [sph] d0"},
      {"unknown back end", edit("L  = 4.00", "L  = 4.00\nback = \"closed\""), "[geometry] back = \"closed\": allowed \"open\" or \"wall\""},
      {"back wall across the inflow", edit(edit("L  = 4.00", "L  = 4.00\nback = \"wall\""), "inflow            = false", "inflow = true"),
       "[geometry] back = \"wall\" with [physics] inflow = true"},
      {"water at rest in a compressible scene", edit("v0 = 10.0", "v0 = 0.0"),
       "[geometry] v0 = 0: a compressible scene is the acoustic impact and needs v0 > 0"},
      {"gauge behind the wall", edit("min_kernel_sum = 0.1", "min_kernel_sum = 0.1\ngauges = [5.0]"), "[probes] gauges = 5: out of range"},
      {"bad escape", p + "\n[checks]\nescape = \"ignore\"\n", "[checks] escape"},
      {"negative Courant limit", p + "\n[checks]\ncourant_max = -1\n", "[checks] courant_max = -1: out of range"},
      {"pressure limit nan", p + "\n[checks]\npressure_max = nan\n", "[checks] pressure_max = nan: out of range"},
      {"experiment name not a string", p + "\n[experiment]\nname = 2\n", "[experiment] name: must be a string"},
      {"unknown experiment", p + "\n[experiment]\nname = \"ritter\"\n",
       "[experiment] name = \"ritter\": allowed \"martin-moyce\" or \"lobovsky\""},
      {"experiment without its name", p + "\n[experiment]\n", "[experiment] name: missing"},
      {"unknown experiment key", p + "\n[experiment]\nname = \"lobovsky\"\nsensor = 2\n", "[experiment] sensor: unknown key"},
      {"experiment without a tank", p + "\n[experiment]\nname = \"lobovsky\"\n",
       "[experiment] name = \"lobovsky\": the experiments are dam breaks in a tank, which needs [geometry] back = \"wall\""},
  };
}

}  // namespace

TEST(SceneBadInput, EveryRowIsRefusedWithANamedError) {
  const auto rows = table();
  ASSERT_GE(rows.size(), 40u);
  for (const Bad& b : rows) {
    std::string got;
    try {
      (void)impact::scene::parse(b.text, "bad.toml");
    } catch (const SceneError& e) {
      got = e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << b.name << ": not a SceneError: " << e.what();
      continue;
    }
    EXPECT_NE(got.find(b.message), std::string::npos) << b.name << ": got \"" << got << "\", wanted \"" << b.message << "\"";
    EXPECT_EQ(got.rfind("bad.toml", 0), 0u) << b.name << ": the error does not start with the file: " << got;
  }
}

TEST(SceneBadInput, MissingAndUnreadableFiles) {
  EXPECT_THROW((void)impact::scene::load("/nonexistent/scene.toml"), SceneError);
  EXPECT_THROW((void)impact::scene::load(std::filesystem::temp_directory_path()), SceneError);
}

// Random byte-level edits of the shipped scenes (flips, deletions,
// insertions, truncations): every text is either a valid scene or refused
// with a SceneError; nothing else escapes and nothing crashes (run under the
// sanitize preset too, where a memory error or undefined behaviour stops it).
TEST(SceneBadInput, RandomByteEditsAreAcceptedOrRefusedNeverCrash) {
  std::mt19937 rng(20261215);
  int accepted = 0, refused = 0;
  for (const char* c : {"1400", "700"}) {
    std::ifstream in(std::string(IMPACT_SOURCE_DIR) + "/scenes/impact-c" + c + ".toml");
    std::ostringstream os;
    os << in.rdbuf();
    const std::string base = os.str();
    for (int k = 0; k < 2000; ++k) {
      std::string t = base;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !t.empty(); ++e) {
        const std::size_t at = rng() % t.size();
        switch (rng() % 4) {
          case 0: t[at] = static_cast<char>(rng() % 256); break;        // flip a byte
          case 1: t.erase(at, 1 + rng() % 8); break;                    // delete a few
          case 2: t.insert(at, 1, static_cast<char>(rng() % 256)); break;  // insert one
          default: t.resize(at); break;                                 // truncate
        }
      }
      try {
        (void)impact::scene::parse(t, "mutated.toml");
        ++accepted;
      } catch (const SceneError& e) {
        ++refused;
        EXPECT_EQ(std::string(e.what()).rfind("mutated.toml", 0), 0u) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "edit " << k << " of impact-c" << c << ": not a SceneError: " << e.what();
      }
    }
  }
  std::printf("random edits: %d accepted, %d refused with a message\n", accepted, refused);
  EXPECT_EQ(accepted + refused, 4000);
  EXPECT_GT(refused, 1000);
}

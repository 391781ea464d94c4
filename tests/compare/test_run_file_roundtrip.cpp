/// \file test_run_file_roundtrip.cpp
/// \brief HDF5 write-read round trips: the h5 layer gives back every
///        attribute, dataset and appended series row bit for bit (NaN
///        included, across chunk boundaries), and a run that the SPH solver
///        writes reads back through compare's reader with the figures the
///        solver reported when it finished.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <vector>

#include "impact/compare/record.hpp"
#include "impact/h5/h5.hpp"
#include "impact/scene/scene.hpp"
#include "impact/sph/run.hpp"
#include "../temp_dir.hpp"

namespace fs = std::filesystem;
using namespace impact;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(H5RoundTrip, AttributesDatasetsAndSeries) {
  const fs::path d = test::temp_dir("h5-roundtrip");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> v1{1.0 / 3.0, -0.0, nan, 1e-300, 6.02214076e23};
  const std::vector<double> v2{1, 2, 3, 4, 5, 6};  // 2 rows of 3
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 300; ++i) rows.push_back({i * 0.1, std::sin(i), i % 7 == 0 ? nan : std::exp(-i * 1e-2)});
  {
    const h5::File f = h5::File::create(d / "t.h5");
    h5::write_attr(f.id(), "a_double", 0.1 + 0.2);
    h5::write_attr(f.id(), "a_int", std::int64_t{-1234567890123});
    h5::write_attr(f.id(), "a_text", std::string("status: failed: step 3, ST 1e-05 s"));
    const h5::Handle g = f.group("series");
    h5::write(g.id(), "v1", v1);
    h5::write(g.id(), "v2", v2, 3);
    h5::Series s(g.id(), "rows", 3, 64);  // chunks of 64 rows: 300 rows cross four boundaries
    for (const auto& r : rows) s.append(r.data());
    EXPECT_EQ(s.rows(), rows.size());
  }
  const h5::File f = h5::File::open_read(d / "t.h5");
  EXPECT_TRUE(same_bits(h5::read_attr_double(f.id(), "a_double"), 0.1 + 0.2));
  EXPECT_EQ(h5::read_attr_int(f.id(), "a_int"), -1234567890123);
  EXPECT_EQ(h5::read_attr_string(f.id(), "a_text"), "status: failed: step 3, ST 1e-05 s");
  EXPECT_FALSE(h5::has_attr(f.id(), "missing"));
  std::vector<hsize_t> dims;
  const auto r1 = h5::read(f.id(), "series/v1", &dims);
  ASSERT_EQ(r1.size(), v1.size());
  for (std::size_t i = 0; i < v1.size(); ++i) EXPECT_TRUE(same_bits(r1[i], v1[i])) << i;
  const auto r2 = h5::read(f.id(), "series/v2", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(r2, v2);
  const auto rr = h5::read(f.id(), "series/rows", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{300, 3}));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(same_bits(rr[i * 3 + k], rows[i][k])) << i << "," << k;
}

// The solver's own summary at the end of a run, against what the reader
// finds in the file: the step count, the CT, the end time and the particles
// written, and the largest sampled field peak no larger than the run's (the
// summary takes every step, the series every sample).
TEST(RunFileRoundTrip, TheReaderFindsWhatTheSolverReported) {
  const fs::path d = test::temp_dir("run-roundtrip");
  scene::Scene s = scene::load(COARSE_SCENE, {"sph.d0=0.05", "sph.threads=1", "run.snapshot_times=[1e-4]"}, "rt");
  sph::RunOptions o;
  o.out_dir = d;
  o.end_time = 2e-4;
  o.progress = false;
  const sph::RunSummary sum = sph::run(s, o);
  const compare::Record r = compare::read_sph(sum.file);
  EXPECT_EQ(r.steps, sum.steps);
  EXPECT_DOUBLE_EQ(r.ct_s, sum.ct_s);
  EXPECT_GT(r.ct_s, 0.);
  ASSERT_FALSE(r.t.empty());
  EXPECT_NEAR(r.t.back(), sum.end_time, s.probes.interval);
  const double sampled = *std::max_element(r.p_max.begin(), r.p_max.end());
  EXPECT_LE(sampled, sum.peak.p * (1. + 1e-12));
  EXPECT_GT(sampled, 0.5 * sum.peak.p);
  ASSERT_EQ(r.snapshots.size(), 1u);
  const auto& sn = r.snapshots[0];
  EXPECT_EQ(sn.x.size(), sum.n_fluid + sum.n_boundary);
}

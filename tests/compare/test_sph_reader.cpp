/// \file test_sph_reader.cpp
/// \brief read_sph on a tiny real run of the coarse scene (made by the
///        compare_sph_run fixture), and its refusals on a missing file and on
///        incomplete copies of that run.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>

#include "impact/compare/record.hpp"
#include "impact/scene/scene.hpp"

namespace fs = std::filesystem;
using impact::compare::read_sph;
using impact::compare::ReadError;
using impact::compare::Record;

namespace {

const fs::path kRun = SPH_RUN_FILE;
constexpr double kEnd = 2e-4;  // the fixture's --end

fs::path copy_of_run(const std::string& name) {
  const fs::path f = fs::temp_directory_path() /
                     ("impact-sph-reader-" + name + "-" + std::to_string(::getpid()) + ".h5");
  fs::copy_file(kRun, f, fs::copy_options::overwrite_existing);
  return f;
}

std::string refusal(const fs::path& file) {
  try {
    (void)read_sph(file);
  } catch (const ReadError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SphReader, ReadsATinyRun) {
  const auto s = impact::scene::load(COARSE_SCENE);
  const Record r = read_sph(kRun);
  EXPECT_EQ(r.solver, "sph");
  EXPECT_EQ(r.heights, s.probes.heights);
  ASSERT_GT(r.t.size(), 10u);
  for (std::size_t i = 1; i < r.t.size(); ++i) EXPECT_GT(r.t[i], r.t[i - 1]);
  EXPECT_NEAR(r.t.back(), kEnd, s.probes.interval);
  ASSERT_EQ(r.probe.size(), r.heights.size());
  for (const auto& p : r.probe) EXPECT_EQ(p.size(), r.t.size());
  for (const auto* f : {&r.p_max, &r.p_max_x, &r.p_max_y, &r.wall_force})
    EXPECT_EQ(f->size(), r.t.size());
  EXPECT_GT(r.steps, 0);
  EXPECT_GT(r.ct_s, 0.);  // a run takes time (the round trip, test_run_file_roundtrip, checks the value)
  // Computing time at each sample: never decreasing, within the run's CT.
  ASSERT_EQ(r.ct.size(), r.t.size());
  for (std::size_t i = 1; i < r.ct.size(); ++i) EXPECT_GE(r.ct[i], r.ct[i - 1]);
  EXPECT_LE(r.ct.back(), r.ct_s);
  EXPECT_NE(r.settings.find("d0 = 0.05"), std::string::npos) << r.settings;
  ASSERT_EQ(r.snapshots.size(), 1u);  // run.snapshot_times = [1e-4]
  EXPECT_NEAR(r.snapshots[0].t, 1e-4, 1e-5);
  EXPECT_EQ(r.snapshots[0].p.size(), r.snapshots[0].x.size());
  EXPECT_EQ(r.snapshots[0].type.size(), r.snapshots[0].x.size());
  // The impact reached the wall: the field peak is of order p_J.
  EXPECT_GT(*std::max_element(r.p_max.begin(), r.p_max.end()), 0.5 * s.p_J());
}

TEST(SphReaderRefuses, MissingFile) {
  const fs::path f = kRun.parent_path() / "no-such-run.h5";
  const std::string m = refusal(f);
  EXPECT_NE(m.find(f.string()), std::string::npos) << m;
}

// The run file as an interrupted run leaves it: complete = 0.
TEST(SphReaderRefuses, RunMarkedIncomplete) {
  const fs::path f = copy_of_run("incomplete");
  const hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t a = H5Aopen(file, "complete", H5P_DEFAULT);
  ASSERT_GE(a, 0);
  const std::int64_t zero = 0;
  EXPECT_GE(H5Awrite(a, H5T_NATIVE_INT64, &zero), 0);
  H5Aclose(a);
  H5Fclose(file);
  const std::string m = refusal(f);
  EXPECT_NE(m.find(f.string()), std::string::npos) << m;
  EXPECT_NE(m.find("not complete"), std::string::npos) << m;
  fs::remove(f);
}

// The run file cut to half its size, as a copy that stopped part way.
TEST(SphReaderRefuses, FileCutShort) {
  const fs::path f = copy_of_run("cut");
  fs::resize_file(f, fs::file_size(f) / 2);
  const std::string m = refusal(f);
  EXPECT_NE(m.find(f.string()), std::string::npos) << m;
  fs::remove(f);
}

/// \file case_schema_test.cpp
/// \brief The OpenFOAM template keeps the schema's names literally: every
///        function object the reader relies on is a dictionary of
///        system/sampling, controlDict pulls in the sampling and the snapshot
///        functions, and Allrun writes the COMPLETE marker the reader parses.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "case_schema.hpp"

namespace schema = impact::foam::schema;

namespace {
std::string text_of(const std::string& rel) {
  std::ifstream in(std::string(IMPACT_SOURCE_DIR) + "/" + rel);
  EXPECT_TRUE(in.good()) << rel;
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}
}  // namespace

TEST(CaseSchema, SamplingDefinesEveryFunctionObjectTheReaderUses) {
  const std::string sampling = text_of("foam_case/system/sampling");
  for (const auto& fo : schema::sampling) {
    const std::regex dict("(^|\\n)" + std::string(fo.name) + "\\s*\\n\\s*\\{");
    EXPECT_TRUE(std::regex_search(sampling, dict)) << fo.name << " is not a dictionary of system/sampling";
  }
}

TEST(CaseSchema, ControlDictPullsInSamplingAndSnapshots) {
  const std::string cd = text_of("foam_case/system/controlDict");
  EXPECT_NE(cd.find("sampling"), std::string::npos);
  EXPECT_NE(cd.find(std::string("$") + schema::key::snapshotFunctions), std::string::npos);
}

TEST(CaseSchema, AllrunWritesTheCompleteMarker) {
  const std::string allrun = text_of("foam_case/Allrun");
  EXPECT_NE(allrun.find(std::string("> ") + schema::complete), std::string::npos);
  EXPECT_NE(allrun.find(std::string(schema::complete_ct) + " %s s\\n" + schema::complete_ranks + " %s"),
            std::string::npos);
}

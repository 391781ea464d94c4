/// \file case_schema_test.cpp
/// \brief The OpenFOAM template keeps the schema's names literally: every
///        function object the reader relies on is a dictionary of
///        system/sampling, controlDict pulls in the sampling and the snapshot
///        functions, and Allrun writes the COMPLETE marker the reader parses;
///        the same for the incompressible files (incompressible/), which
///        Allrun lays over the template when caseSettings' solver says so.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "impact/foam/case_schema.hpp"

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

namespace {
template <std::size_t N>
void expect_dictionaries(const std::string& file, const schema::FunctionObject (&fos)[N]) {
  const std::string sampling = text_of(file);
  for (const auto& fo : fos) {
    const std::regex dict("(^|\\n)" + std::string(fo.name) + "\\s*\\n\\s*\\{");
    EXPECT_TRUE(std::regex_search(sampling, dict)) << fo.name << " is not a dictionary of " << file;
  }
}
void expect_pulls_in_sampling(const std::string& file, const char* application) {
  const std::string cd = text_of(file);
  EXPECT_NE(cd.find("sampling"), std::string::npos) << file;
  EXPECT_NE(cd.find(std::string("$") + schema::key::snapshotFunctions), std::string::npos) << file;
  EXPECT_TRUE(std::regex_search(cd, std::regex(std::string("\\napplication\\s+") + application + ";"))) << file;
}
}  // namespace

TEST(CaseSchema, SamplingDefinesEveryFunctionObjectTheReaderUses) {
  expect_dictionaries("foam_case/system/sampling", schema::sampling);
  expect_dictionaries("foam_case/incompressible/system/sampling", schema::sampling_incompressible);
}

TEST(CaseSchema, ControlDictPullsInSamplingAndSnapshots) {
  expect_pulls_in_sampling("foam_case/system/controlDict", schema::compressible_solver);
  expect_pulls_in_sampling("foam_case/incompressible/system/controlDict", schema::incompressible_solver);
}

TEST(CaseSchema, SolutionDictionariesReadTheSceneSettings) {
  for (const std::string dir : {"foam_case/system/", "foam_case/incompressible/system/"}) {
    const std::string sol = text_of(dir + "fvSolution"), sch = text_of(dir + "fvSchemes");
    for (const auto* t : {&sol, &sch}) EXPECT_NE(t->find("#include \"caseSettings\""), std::string::npos) << dir;
    EXPECT_TRUE(std::regex_search(sol, std::regex(std::string("p_rgh\\s*\\{[^}]*tolerance\\s+\\$") +
                                                  schema::key::pTolerance + ";")))
        << dir << "fvSolution: p_rgh's tolerance";
    EXPECT_NE(sol.find(std::string("nCorrectors     $") + schema::key::nCorrectors + ";"), std::string::npos) << dir;
    EXPECT_NE(sch.find(std::string("default         $") + schema::key::ddtScheme + ";"), std::string::npos) << dir;
  }
}

TEST(CaseSchema, AllrunRunsTheSolverCaseSettingsNames) {
  const std::string allrun = text_of("foam_case/Allrun");
  EXPECT_NE(allrun.find(std::string("$1 == \"") + schema::key::solver + "\""), std::string::npos);
  EXPECT_NE(allrun.find(std::string(schema::incompressible_solver) + ")"), std::string::npos);
  EXPECT_NE(allrun.find("$template/incompressible/"), std::string::npos);
}

TEST(CaseSchema, AllrunWritesTheCompleteMarker) {
  const std::string allrun = text_of("foam_case/Allrun");
  EXPECT_NE(allrun.find(std::string("> ") + schema::complete), std::string::npos);
  EXPECT_NE(allrun.find(std::string(schema::complete_ct) + " %s s\\n" + schema::complete_ranks + " %s"),
            std::string::npos);
}

/// \file case_schema_test.cpp
/// \brief The OpenFOAM template keeps the schema's names literally: every
///        function object the reader relies on is a dictionary of
///        system/sampling, and controlDict pulls in the sampling and the
///        snapshot functions; the same for the incompressible files
///        (incompressible/), which Allrun lays over the template when
///        caseSettings' solver says so.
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

// foam_case/Allrun's use of the schema is tested by what it does, not by
// its text: the interFoam case runs from caseSettings' solver
// (test_case_inflow: the reader finds "interFoam, ... 1 rank"), and COMPLETE
// gives the reader its CT and ranks (test_foam_reader: ", 2 ranks" of the
// parallel case; the reader refuses a case without COMPLETE).

/// \file case_value_main.cpp
/// \brief `case-value DICT KEY...`: the value of each scalar entry
///        `KEY value;` of an OpenFOAM dictionary (caseSettings), one line
///        each, an empty line for a key it does not have. The case's scripts
///        (foam_case/Allrun, check-log) read caseSettings through it, with
///        the reader compare uses. Exit 4 when the dictionary cannot be read,
///        2 on a bad command line.
#include <cstdio>

#include "impact/foam/case_dict.hpp"
#include "impact/scene/exit_codes.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: case-value DICT KEY...\n");
    return impact::kExitUsage;
  }
  try {
    const auto e = impact::foam::read_entries(argv[1]);
    for (int k = 2; k < argc; ++k) {
      const auto it = e.find(argv[k]);
      std::printf("%s\n", it == e.end() ? "" : it->second.c_str());
    }
  } catch (const impact::foam::DictError& e) {
    std::fprintf(stderr, "case-value: %s\n", e.what());
    return impact::kExitBadInput;
  }
  return impact::kExitOk;
}

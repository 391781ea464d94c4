cmake_minimum_required(VERSION 3.25)
project(impact_suite VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IMPACT_BUILD_TESTS "Build the test suite" ON)
option(IMPACT_BUILD_BENCH "Build the benchmarks" ON)
option(IMPACT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(IMPACT_SANITIZE)
  # Every target, libraries included: a report stops the program (no recovery).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ImpactWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt 9 REQUIRED)  # the one way the suite formats numbers into text

# Version string recorded in every output file.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  OUTPUT_VARIABLE IMPACT_GIT_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(NOT IMPACT_GIT_VERSION)
  set(IMPACT_GIT_VERSION "unknown")
endif()
set(IMPACT_VERSION_STRING "${PROJECT_VERSION}+${IMPACT_GIT_VERSION}")

add_subdirectory(scene)
add_subdirectory(h5)
add_subdirectory(compare)
add_subdirectory(foam_case)
add_subdirectory(sph)
add_subdirectory(plan)

if(IMPACT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# The speed/accuracy study is always built (./Allrun --study); the
# benchmarks with IMPACT_BUILD_BENCH.
add_subdirectory(bench)

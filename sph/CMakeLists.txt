configure_file(include/impact/sph/version.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/impact/sph/version.hpp @ONLY)

add_library(impact_sph
  src/particles.cpp
  src/cell_list.cpp
  src/pair_list.cpp
  src/solver.cpp
  src/term_power.cpp
  src/integrator.cpp
  src/adami_wall.cpp
  src/observables.cpp
  src/checks.cpp
  src/geometry.cpp
  src/inflow.cpp
  src/run.cpp)
add_library(impact::sph ALIAS impact_sph)
target_include_directories(impact_sph PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_features(impact_sph PUBLIC cxx_std_20)
# The pair pass in float (positions, state and sums in double): measured in
# docs/performance.md, off by default.
option(IMPACT_SPH_PAIR_FLOAT "Compute the SPH pair pass in float" OFF)
if(IMPACT_SPH_PAIR_FLOAT)
  target_compile_definitions(impact_sph PUBLIC IMPACT_SPH_PAIR_FLOAT)
endif()
target_link_libraries(impact_sph
  PUBLIC impact::scene Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE impact::h5 impact::warnings impact::fast)

add_executable(sph app/sph_main.cpp)
target_link_libraries(sph PRIVATE impact::sph CLI11::CLI11 impact::warnings)

add_library(impact_compare src/reference.cpp src/record.cpp src/paper.cpp src/tables.cpp
  src/figures.cpp src/long_term.cpp src/check.cpp src/summary.cpp src/foam_reader.cpp src/solvers.cpp
  src/experiment.cpp)
add_library(impact::compare ALIAS impact_compare)
target_include_directories(impact_compare PUBLIC include)
target_compile_features(impact_compare PUBLIC cxx_std_20)
target_link_libraries(impact_compare PUBLIC impact::scene
  PRIVATE impact::h5 impact::foam_settings tomlplusplus::tomlplusplus impact::warnings)

add_executable(compare app/compare_main.cpp)
target_link_libraries(compare PRIVATE impact::compare impact::scene CLI11::CLI11 impact::warnings)

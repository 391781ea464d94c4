# By job: readers (one per solver), metrics (the references and every
# table's figures), report (CSV, Markdown, figures, check, summary).
add_library(impact_compare
  src/readers/record.cpp src/readers/foam_reader.cpp src/readers/foam_files.cpp src/readers/csv.cpp
  src/readers/results.cpp
  src/metrics/reference.cpp src/metrics/paper.cpp src/metrics/tables.cpp src/metrics/long_term.cpp
  src/metrics/experiment.cpp
  src/report/csv.cpp src/report/markdown.cpp src/report/figures.cpp src/report/check.cpp src/report/summary.cpp
  src/solvers.cpp)
add_library(impact::compare ALIAS impact_compare)
target_include_directories(impact_compare PUBLIC include)
# The figures' static gnuplot scripts, read from the source tree.
target_compile_definitions(impact_compare PRIVATE IMPACT_GNUPLOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gnuplot")
target_compile_features(impact_compare PUBLIC cxx_std_20)
target_link_libraries(impact_compare PUBLIC impact::scene
  PRIVATE impact::h5 impact::foam_schema tomlplusplus::tomlplusplus impact::warnings)

add_executable(compare app/compare_main.cpp)
target_link_libraries(compare PRIVATE impact::compare impact::scene CLI11::CLI11 impact::warnings)

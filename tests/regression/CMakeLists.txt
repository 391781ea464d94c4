# Regression tests of solver agreement (label regression): the tiny scene
# through both real solvers and `compare check`, and the whole pipeline
# through `Allrun --quick` in a temporary folder.
get_filename_component(_impact_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
find_program(IMPACT_GNUPLOT gnuplot)
if(IMPACT_COMPRESSIBLE_INTER_FOAM AND IMPACT_GNUPLOT)
  add_test(NAME regression_tiny
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_tiny.sh ${_impact_root} ${PROJECT_BINARY_DIR})
  add_test(NAME regression_allrun_quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_allrun_quick.sh ${_impact_root} ${PROJECT_BINARY_DIR})
  set_tests_properties(regression_tiny regression_allrun_quick PROPERTIES
    LABELS regression TIMEOUT 900 RUN_SERIAL TRUE)
else()
  message(STATUS "compressibleInterFoam or gnuplot not found: the regression tests are skipped")
endif()

# Regression tests of solver agreement (label regression): the tiny scene
# through both real solvers and `compare check`, and the whole pipeline
# through `Allrun --quick` in a temporary folder; the speed/accuracy study's
# reduced grid through `Allrun --study --quick`.
get_filename_component(_impact_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# Always registered: without OpenFOAM or gnuplot they report as skipped.
foreach(_t tiny tiny_short tiny_long tiny_dam allrun_quick study_quick)
  add_test(NAME regression_${_t}
    COMMAND bash ${_impact_root}/tests/needs.sh compressibleInterFoam blockMesh gnuplot --
            bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${_t}.sh ${_impact_root} ${PROJECT_BINARY_DIR})
  set_tests_properties(regression_${_t} PROPERTIES
    LABELS regression TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endforeach()

# Tests of the OpenFOAM case (label foam): foam-settings against the scene
# library, and the real Allrun on a coarse scene in temporary folders.
get_filename_component(_impact_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_executable(foam_settings_test foam_settings_test.cpp)
target_link_libraries(foam_settings_test PRIVATE impact::foam_settings GTest::gtest_main impact::warnings)
target_compile_definitions(foam_settings_test PRIVATE
  FOAM_SETTINGS_BIN="$<TARGET_FILE:foam-settings>"
  IMPACT_SOURCE_DIR="${_impact_root}"
  FOAM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME foam_settings COMMAND foam_settings_test)
set_tests_properties(foam_settings PROPERTIES LABELS foam)

# Always registered: without OpenFOAM on PATH they report as skipped
# (tests/needs.sh exits 77), so the summary says how many did not run.
# Allrun finds foam-settings in $IMPACT_BUILD_DIR/foam_case/
set(_foam_env "IMPACT_BUILD_DIR=$<TARGET_FILE_DIR:foam-settings>/..")
foreach(_t coarse parallel failure ramp checks)
  add_test(NAME foam_case_${_t}
    COMMAND bash ${_impact_root}/tests/needs.sh compressibleInterFoam blockMesh --
            bash ${CMAKE_CURRENT_SOURCE_DIR}/test_case_${_t}.sh ${_impact_root} ${CMAKE_CURRENT_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(foam_case_${_t} PROPERTIES
    LABELS foam ENVIRONMENT "${_foam_env}" TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endforeach()

# The suite's own solver (foam_case/solvers/): Debian's compressibleInterFoam
# bit for bit without cavitation, and a restart that repeats the straight
# run. Skipped (77) where it was not built.
foreach(_t solver_bitwise restart_exact water_mass)
  add_test(NAME foam_${_t}
    COMMAND bash ${_impact_root}/tests/needs.sh compressibleInterFoam blockMesh foamDictionary --
            bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${_t}.sh ${_impact_root} ${CMAKE_CURRENT_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(foam_${_t} PROPERTIES
    LABELS foam ENVIRONMENT "${_foam_env}" TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endforeach()

# The template's literal names against the case schema.
add_executable(case_schema_test case_schema_test.cpp)
target_link_libraries(case_schema_test PRIVATE impact::foam_settings GTest::gtest_main impact::warnings)
target_compile_definitions(case_schema_test PRIVATE IMPACT_SOURCE_DIR="${_impact_root}")
gtest_discover_tests(case_schema_test PROPERTIES LABELS unit)

# The OpenFOAM log checks on hand-made logs (bash and awk only).
add_test(NAME foam_check_log
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_check_log.sh ${_impact_root})
set_tests_properties(foam_check_log PROPERTIES LABELS unit
  ENVIRONMENT "IMPACT_CASE_VALUE=$<TARGET_FILE:case-value>")

# The incompressible case (interFoam, the inlet at x = 0): Allrun on the tiny
# long-term scene (about 10 s), then the physics of the run and the reader's
# refusals. Always registered: without OpenFOAM the run and the tests report
# as skipped.
set(_inflow_scene "${CMAKE_CURRENT_SOURCE_DIR}/long-tiny.toml")
set(_inflow_run "${CMAKE_CURRENT_BINARY_DIR}/runs/inflow")
add_test(NAME foam_case_inflow_run
  COMMAND bash ${_impact_root}/tests/needs.sh interFoam blockMesh setExprBoundaryFields --
          bash -c "rm -rf \"$1\" && \"$0\" \"$2\" --out \"$1\""
          ${_impact_root}/foam_case/Allrun ${_inflow_run} ${_inflow_scene})
set_tests_properties(foam_case_inflow_run PROPERTIES
  FIXTURES_SETUP foam_inflow LABELS foam ENVIRONMENT "${_foam_env}"
  TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

add_executable(test_case_inflow test_case_inflow.cpp)
target_link_libraries(test_case_inflow PRIVATE impact::compare impact::foam_schema GTest::gtest_main impact::warnings)
target_compile_definitions(test_case_inflow PRIVATE
  INFLOW_RUN_DIR="${_inflow_run}" INFLOW_SCENE="${_inflow_scene}" NEEDS_SH="${_impact_root}/tests/needs.sh")
gtest_add_tests(TARGET test_case_inflow TEST_LIST _inflow_tests)
set_tests_properties(${_inflow_tests} PROPERTIES
  LABELS foam FIXTURES_REQUIRED foam_inflow SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

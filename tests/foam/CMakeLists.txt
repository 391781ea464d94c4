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

# The template's literal names against the case schema.
add_executable(case_schema_test case_schema_test.cpp)
target_link_libraries(case_schema_test PRIVATE impact::foam_settings GTest::gtest_main impact::warnings)
target_compile_definitions(case_schema_test PRIVATE IMPACT_SOURCE_DIR="${_impact_root}")
gtest_discover_tests(case_schema_test PROPERTIES LABELS unit)

# The OpenFOAM log checks on hand-made logs (bash and awk only).
add_test(NAME foam_check_log
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_check_log.sh ${_impact_root})
set_tests_properties(foam_check_log PROPERTIES LABELS unit)

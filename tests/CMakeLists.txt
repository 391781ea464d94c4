include(GoogleTest)

# Unit tests of each room, one executable per room.
add_executable(test_scene test_scene.cpp test_scene_bad_input.cpp test_scene_decisions.cpp)
target_link_libraries(test_scene PRIVATE impact::scene GTest::gtest_main impact::warnings)
target_compile_definitions(test_scene PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_scene PROPERTIES LABELS unit)

add_executable(test_plan test_plan.cpp)
target_link_libraries(test_plan PRIVATE impact::plan impact::h5 GTest::gtest_main impact::warnings)
gtest_discover_tests(test_plan PROPERTIES LABELS unit)
# its own process: a failing job's stop (plan::interrupt) stays in it
add_executable(test_pool test_pool.cpp)
target_link_libraries(test_pool PRIVATE impact::plan GTest::gtest_main impact::warnings)
gtest_discover_tests(test_pool PROPERTIES LABELS unit)

add_executable(test_sph_core test_kernel.cpp test_cell_list.cpp test_eos.cpp)
target_link_libraries(test_sph_core PRIVATE impact::sph GTest::gtest_main impact::warnings)
gtest_discover_tests(test_sph_core PROPERTIES LABELS unit)

add_executable(test_sph_terms test_sph_terms.cpp test_sph_checks.cpp test_sph_shifting.cpp test_sph_rates.cpp
               test_sph_gradients.cpp)
target_link_libraries(test_sph_terms PRIVATE impact::sph impact::compare impact::h5 GTest::gtest_main
  impact::warnings)
target_compile_definitions(test_sph_terms PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_sph_terms PROPERTIES LABELS physics ENVIRONMENT OMP_NUM_THREADS=1)

# The power of each SPH term (Solver::term_power) against the energy it moves.
add_executable(test_term_power test_term_power.cpp)
target_link_libraries(test_term_power PRIVATE impact::sph GTest::gtest_main impact::warnings)
gtest_discover_tests(test_term_power PROPERTIES LABELS physics ENVIRONMENT OMP_NUM_THREADS=1)

add_executable(test_reference test_reference.cpp)
target_link_libraries(test_reference PRIVATE impact::compare GTest::gtest_main impact::warnings)
gtest_discover_tests(test_reference PROPERTIES LABELS unit)

add_executable(test_sph_physics test_sph_physics.cpp test_sph_run.cpp)
target_link_libraries(test_sph_physics PRIVATE impact::sph impact::compare impact::h5
  GTest::gtest_main impact::warnings)
target_compile_definitions(test_sph_physics PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPACT_SPH_BIN="$<TARGET_FILE:sph>")
add_dependencies(test_sph_physics sph)
# One OpenMP thread per test: ctest runs tests side by side.
gtest_discover_tests(test_sph_physics PROPERTIES LABELS physics TIMEOUT 600
  ENVIRONMENT OMP_NUM_THREADS=1
  DISCOVERY_TIMEOUT 60)

add_executable(test_compare_tables test_compare_tables.cpp)
target_link_libraries(test_compare_tables PRIVATE impact::compare impact::scene GTest::gtest_main impact::warnings)
target_compile_definitions(test_compare_tables PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_compare_tables PROPERTIES LABELS unit)

add_executable(test_figures test_figures.cpp)
target_link_libraries(test_figures PRIVATE impact::compare GTest::gtest_main impact::warnings)
gtest_discover_tests(test_figures PROPERTIES LABELS unit)

add_executable(test_experiment test_experiment.cpp)
target_link_libraries(test_experiment PRIVATE impact::compare impact::scene GTest::gtest_main impact::warnings)
target_compile_definitions(test_experiment PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_experiment PROPERTIES LABELS unit)

# The sph command on bad input.
add_test(NAME sph_cli_bad_input
  COMMAND ${CMAKE_COMMAND} -DSPH=$<TARGET_FILE:sph> -DSRC=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli -P ${CMAKE_CURRENT_SOURCE_DIR}/sph_cli.cmake)
set_tests_properties(sph_cli_bad_input PROPERTIES LABELS unit)

# The compare command on bad input.
add_test(NAME compare_cli_bad_input
  COMMAND ${CMAKE_COMMAND} -DCOMPARE=$<TARGET_FILE:compare> -DSPH=$<TARGET_FILE:sph> -DSRC=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/compare_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_cli.cmake)
set_tests_properties(compare_cli_bad_input PROPERTIES LABELS unit)

# The study command (and ./Allrun --study) on bad input.
add_test(NAME study_cli_bad_input
  COMMAND ${CMAKE_COMMAND} -DSTUDY=$<TARGET_FILE:study> -DSRC=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/study_cli.cmake)
set_tests_properties(study_cli_bad_input PROPERTIES LABELS unit)
# The study's runs shared: a run two groups ask for is made once.
add_test(NAME study_same_run_once
  COMMAND ${CMAKE_COMMAND} -DSTUDY=$<TARGET_FILE:study> -DSRC=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/study_runs -P ${CMAKE_CURRENT_SOURCE_DIR}/study_runs.cmake)
set_tests_properties(study_same_run_once PROPERTIES LABELS unit ENVIRONMENT "IMPACT_BUILD_DIR=${PROJECT_BINARY_DIR}")
# conduct (the main job's work on its scenes) on bad input.
add_test(NAME conduct_cli_bad_input
  COMMAND ${CMAKE_COMMAND} -DCONDUCT=$<TARGET_FILE:conduct> -DSRC=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/conduct_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/conduct_cli.cmake)
set_tests_properties(conduct_cli_bad_input PROPERTIES LABELS unit)
add_subdirectory(foam)
add_subdirectory(compare)
add_subdirectory(regression)

# Every public header compiles on its own (includes what it uses).
file(GLOB _impact_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/*/include/impact/*/*.hpp")
set(_header_sources "")
foreach(_h IN LISTS _impact_headers)
  string(MAKE_C_IDENTIFIER "${_h}" _id)
  set(_src "${CMAKE_CURRENT_BINARY_DIR}/headers/${_id}.cpp")
  file(CONFIGURE OUTPUT "${_src}" CONTENT "#include \"${_h}\"\n")
  list(APPEND _header_sources "${_src}")
endforeach()
add_library(impact_header_check OBJECT ${_header_sources})
target_link_libraries(impact_header_check PRIVATE impact::sph impact::compare impact::scene impact::h5
  impact::foam_settings impact::plan impact::warnings)

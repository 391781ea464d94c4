# The comparison library's readers on real solver outputs, made by fixtures in
# this build folder: a tiny SPH run (label compare) and coarse OpenFOAM runs,
# straight, restarted and on two ranks (labels compare and foam).
get_filename_component(_impact_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(_coarse "${_impact_root}/tests/foam/coarse.toml")
set(_runs "${CMAKE_CURRENT_BINARY_DIR}/runs")

# SPH: 800 particles to 2e-4 s, one snapshot (well under a second)
add_test(NAME compare_sph_run
  COMMAND $<TARGET_FILE:sph> run ${_coarse} --out ${_runs}/sph --end 2e-4 --quiet
          --set sph.d0=0.05 --set sph.threads=1 --set "run.snapshot_times=[1e-4]")
set_tests_properties(compare_sph_run PROPERTIES
  FIXTURES_SETUP compare_sph LABELS compare ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 60)

add_executable(test_sph_reader test_sph_reader.cpp)
target_link_libraries(test_sph_reader PRIVATE impact::compare impact::h5 GTest::gtest_main impact::warnings)
target_compile_definitions(test_sph_reader PRIVATE
  SPH_RUN_FILE="${_runs}/sph/coarse.h5" COARSE_SCENE="${_coarse}")
gtest_discover_tests(test_sph_reader PROPERTIES LABELS compare FIXTURES_REQUIRED compare_sph)

# OpenFOAM: the coarse case to 2e-4 s three ways (about 15 s in all). Always
# registered: without OpenFOAM the fixture and the reader tests report as
# skipped.
add_test(NAME compare_foam_runs
  COMMAND bash ${_impact_root}/tests/needs.sh compressibleInterFoam blockMesh --
          bash ${CMAKE_CURRENT_SOURCE_DIR}/make_foam_runs.sh ${_impact_root} ${_coarse} ${_runs}/foam)
set_tests_properties(compare_foam_runs PROPERTIES
  FIXTURES_SETUP compare_foam LABELS "compare;foam"
  ENVIRONMENT "IMPACT_BUILD_DIR=$<TARGET_FILE_DIR:foam-settings>/.."
  TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

add_executable(test_foam_reader test_foam_reader.cpp)
target_link_libraries(test_foam_reader PRIVATE impact::compare GTest::gtest_main impact::warnings)
target_compile_definitions(test_foam_reader PRIVATE
  FOAM_RUNS_DIR="${_runs}/foam" COARSE_SCENE="${_coarse}" NEEDS_SH="${_impact_root}/tests/needs.sh")
# (gtest_add_tests: its list of tests takes a list-valued LABELS)
gtest_add_tests(TARGET test_foam_reader TEST_LIST _foam_reader_tests)
set_tests_properties(${_foam_reader_tests} PROPERTIES
  LABELS "compare;foam" FIXTURES_REQUIRED compare_foam SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# HDF5 round trips: the h5 layer, and a run written by the solver read back.
add_executable(test_run_file_roundtrip test_run_file_roundtrip.cpp)
target_link_libraries(test_run_file_roundtrip PRIVATE impact::compare impact::sph impact::h5 GTest::gtest_main
  impact::warnings)
target_compile_definitions(test_run_file_roundtrip PRIVATE COARSE_SCENE="${_coarse}")
gtest_discover_tests(test_run_file_roundtrip PROPERTIES LABELS compare ENVIRONMENT OMP_NUM_THREADS=1)

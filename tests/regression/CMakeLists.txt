# Regression tests of solver agreement (label regression): the tiny scene
# through both real solvers and `compare check`, and the whole pipeline
# through `Allrun --quick` in a temporary folder; the speed/accuracy study's
# reduced grid through `Allrun --study --quick`.
get_filename_component(_impact_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# Always registered: without OpenFOAM or gnuplot they report as skipped.
foreach(_t tiny tiny_short tiny_long tiny_dam allrun_quick)
  add_test(NAME regression_${_t}
    COMMAND bash ${_impact_root}/tests/needs.sh compressibleInterFoam blockMesh gnuplot --
            bash ${CMAKE_CURRENT_SOURCE_DIR}/test_${_t}.sh ${_impact_root} ${PROJECT_BINARY_DIR})
  set_tests_properties(regression_${_t} PROPERTIES
    LABELS regression TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endforeach()

# The study's reduced grid with the local runner (its results kept for the
# next test), then through a one-node Slurm started by the test itself
# (Debian's slurm-wlm and munge; skipped with the reason where they cannot
# start): the same tables but for the computing times.
set(_study_local "${CMAKE_CURRENT_BINARY_DIR}/study-quick-local")
add_test(NAME regression_study_quick
  COMMAND bash ${_impact_root}/tests/needs.sh compressibleInterFoam blockMesh gnuplot --
          bash ${CMAKE_CURRENT_SOURCE_DIR}/test_study_quick.sh ${_impact_root} ${PROJECT_BINARY_DIR} ${_study_local})
set_tests_properties(regression_study_quick PROPERTIES
  LABELS regression TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77 FIXTURES_SETUP study_local)
add_test(NAME regression_study_slurm
  COMMAND bash ${_impact_root}/tests/needs.sh compressibleInterFoam blockMesh gnuplot sbatch slurmctld slurmd munged mungekey --
          bash ${CMAKE_CURRENT_SOURCE_DIR}/test_study_slurm.sh ${_impact_root} ${PROJECT_BINARY_DIR} ${_study_local})
set_tests_properties(regression_study_slurm PROPERTIES
  LABELS regression TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77 FIXTURES_REQUIRED study_local)

# The compare command refuses bad input with a named error and a non-zero
# exit, and writes no tables for a refused report.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
set(scene ${SRC}/scenes/impact-c1400.toml)
expect_failure("no command" "usage" ${COMPARE})
expect_failure("unknown command" "unknown command 'plot'" ${COMPARE} plot)
expect_failure("missing scene" "no-such.toml: cannot open"
  ${COMPARE} report ${WORK}/no-such.toml --out ${WORK}/out)
expect_failure("missing SPH run" "no-such.h5"
  ${COMPARE} report ${scene} --sph ${WORK}/no-such.h5 --out ${WORK}/out)
expect_failure("missing OpenFOAM case" "no-such-case: no such case folder"
  ${COMPARE} report ${scene} --foam ${WORK}/no-such-case --out ${WORK}/out)
expect_failure("unknown option" "unknown option --fast" ${COMPARE} report ${scene} --fast --out ${WORK}/out)
expect_failure("bad override" "\\[fluid\\] c0"
  ${COMPARE} report ${scene} --set fluid.c0=-1.0 --out ${WORK}/out)
expect_failure("missing tables" "very_short.csv: cannot open"
  ${COMPARE} check --tolerances ${SRC}/scenes/targets.toml ${WORK}/empty)
expect_failure("missing tolerance file" "no-such-tol.toml"
  ${COMPARE} check --tolerances ${WORK}/no-such-tol.toml ${WORK})
expect_failure("summary without tables" "very_short.csv: cannot open"
  ${COMPARE} summary ${WORK}/empty --out ${WORK}/summary)
if(EXISTS ${WORK}/out OR EXISTS ${WORK}/summary/REPORT.md)
  message(FATAL_ERROR "a refused command wrote results")
endif()

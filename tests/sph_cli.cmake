# The sph command refuses bad input with a named error and a non-zero exit,
# and writes no run file.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
expect_failure("missing file" "no-such.toml: cannot open"
  ${SPH} run ${WORK}/no-such.toml --out ${WORK}/out)
file(WRITE ${WORK}/bad.toml "[geometry]\nh0 = 0.5\nv0 = 10.0\nL = 4.0\n[fluid]\nrho0 = 1000.0\nc0 = -5.0\n[run]\nend_time = 1e-3\n[probes]\nheights = [0.01]\n")
expect_failure("bad value" "bad.toml: \\[fluid\\] c0 = -5: out of range"
  ${SPH} run ${WORK}/bad.toml --out ${WORK}/out)
expect_failure("bad override" "\\[sph\\] boundary"
  ${SPH} run ${SRC}/scenes/impact-c1400.toml --out ${WORK}/out --set "sph.boundary=\"mirror\"")
expect_failure("unknown option" "unknown option"
  ${SPH} run ${SRC}/scenes/impact-c1400.toml --fast)
expect_failure("bad end" "--end"
  ${SPH} run ${SRC}/scenes/impact-c1400.toml --end -1)
if(EXISTS ${WORK}/out)
  file(GLOB written ${WORK}/out/*)
  if(written)
    message(FATAL_ERROR "a refused run wrote files: ${written}")
  endif()
endif()

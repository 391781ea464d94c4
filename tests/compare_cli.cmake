# The compare command: --help on the command and each subcommand, and bad
# input refused with a named error on stderr and the exit code of its kind
# (cli_expect.cmake); a refused report or summary writes no results.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
set(scene ${SRC}/scenes/impact-c1400.toml)

# Help.
expect_help("compare" "Usage: compare \\[OPTIONS\\] SUBCOMMAND.*report.*check.*summary.*metrics" ${COMPARE})
expect_help("compare report" "Usage: compare report \\[OPTIONS\\] SCENE.*--set.*--sph.*--foam.*--out.*--no-figures"
  ${COMPARE} report)
expect_help("compare SCENE" "Usage: compare report " ${COMPARE} ${scene})
expect_help("compare check" "Usage: compare check \\[OPTIONS\\] DIR.*--tolerances" ${COMPARE} check)
expect_help("compare summary" "Usage: compare summary \\[OPTIONS\\] SCENE_DIR.*--out.*--targets" ${COMPARE} summary)
expect_help("compare metrics" "Usage: compare metrics \\[OPTIONS\\] SCENE.*--set.*--sph" ${COMPARE} metrics)

# Bad command line: 2.
expect_exit("no command" ${EXIT_USAGE} "Usage: compare" ${COMPARE})
expect_exit("unknown command" ${EXIT_USAGE} "unknown command 'plot'" ${COMPARE} plot)
expect_exit("unknown option" ${EXIT_USAGE} "compare: unknown option --fast"
  ${COMPARE} report ${scene} --fast --out ${WORK}/out)
expect_exit("unknown option, short form" ${EXIT_USAGE} "unknown option --fast"
  ${COMPARE} ${scene} --fast --out ${WORK}/out)
expect_exit("missing option value" ${EXIT_USAGE} "--out needs a value" ${COMPARE} report ${scene} --out)
expect_exit("missing --out" ${EXIT_USAGE} "--out is required" ${COMPARE} report ${scene} --sph ${WORK}/x.h5)
expect_exit("two scenes" ${EXIT_USAGE} "one scene file only"
  ${COMPARE} report ${scene} ${scene} --out ${WORK}/out)
expect_exit("malformed override" ${EXIT_USAGE} "override 'fluid.c0': expected table.key=value"
  ${COMPARE} report ${scene} --set fluid.c0 --out ${WORK}/out)
expect_exit("check without tolerances" ${EXIT_USAGE} "--tolerances is required" ${COMPARE} check ${WORK})
expect_exit("check without folders" ${EXIT_USAGE} "DIR is required"
  ${COMPARE} check --tolerances ${SRC}/scenes/targets.toml)
expect_exit("metrics without run" ${EXIT_USAGE} "--sph is required" ${COMPARE} metrics ${scene})
expect_exit("summary unknown option" ${EXIT_USAGE} "unknown option --set"
  ${COMPARE} summary ${WORK}/empty --out ${WORK}/summary --set a.b=1)

# Bad scene: 3.
expect_exit("missing scene" ${EXIT_BAD_SCENE} "no-such.toml: cannot open"
  ${COMPARE} report ${WORK}/no-such.toml --out ${WORK}/out)
expect_exit("bad override" ${EXIT_BAD_SCENE} "\\[fluid\\] c0"
  ${COMPARE} report ${scene} --set fluid.c0=-1.0 --out ${WORK}/out)
expect_exit("metrics, missing scene" ${EXIT_BAD_SCENE} "no-such.toml: cannot open"
  ${COMPARE} metrics ${WORK}/no-such.toml --sph ${WORK}/no-such.h5)

# Bad input data: 4.
expect_exit("missing SPH run" ${EXIT_BAD_INPUT} "no-such.h5"
  ${COMPARE} report ${scene} --sph ${WORK}/no-such.h5 --out ${WORK}/out)
file(WRITE ${WORK}/not-a-run.h5 "not HDF5\n")
expect_exit("unreadable SPH run" ${EXIT_BAD_INPUT} "not-a-run.h5"
  ${COMPARE} metrics ${scene} --sph ${WORK}/not-a-run.h5)
expect_exit("missing OpenFOAM case" ${EXIT_BAD_INPUT} "no-such-case: no such case folder"
  ${COMPARE} report ${scene} --foam ${WORK}/no-such-case --out ${WORK}/out)
expect_exit("missing tables" ${EXIT_BAD_INPUT} "very_short.csv: cannot open"
  ${COMPARE} check --tolerances ${SRC}/scenes/targets.toml ${WORK}/empty)
expect_exit("missing tolerance file" ${EXIT_BAD_INPUT} "no-such-tol.toml"
  ${COMPARE} check --tolerances ${WORK}/no-such-tol.toml ${WORK})
file(WRITE ${WORK}/bad-tol.toml "[nope]\nsph = 0.1\n")
expect_exit("bad tolerance file" ${EXIT_BAD_INPUT} "bad-tol.toml: unknown table \\[nope\\]"
  ${COMPARE} check --tolerances ${WORK}/bad-tol.toml ${WORK})
expect_exit("summary without tables" ${EXIT_BAD_INPUT} "very_short.csv: cannot open"
  ${COMPARE} summary ${WORK}/empty --out ${WORK}/summary)

if(EXISTS ${WORK}/out OR EXISTS ${WORK}/summary/REPORT.md)
  message(FATAL_ERROR "a refused command wrote results")
endif()

# compare check on a table: 0 within the tolerance, 1 naming the row outside.
file(MAKE_DIRECTORY ${WORK}/tables)
file(WRITE ${WORK}/tables/very_short.csv "solver,c0,st,peak_pa,pj_pa,rel_err,ct_s\nsph,1400,0.0003,15400000,14000000,0.1,\n")
file(WRITE ${WORK}/loose.toml "[very_short]\nsph = 0.2\n")
file(WRITE ${WORK}/tight.toml "[very_short]\nsph = 0.05\n")
execute_process(COMMAND ${COMPARE} check --tolerances ${WORK}/loose.toml ${WORK}/tables
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXIT_OK} OR NOT out MATCHES "ok   .*1 comparisons, 0 outside")
  message(FATAL_ERROR "check within tolerance: exit ${rc}:\n${out}\n${err}")
endif()
execute_process(COMMAND ${COMPARE} check --tolerances ${WORK}/tight.toml ${WORK}/tables
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXIT_FAILED} OR NOT out MATCHES "FAIL .*very_short.csv.*1 outside tolerance")
  message(FATAL_ERROR "check outside tolerance: exit ${rc}, expected ${EXIT_FAILED}:\n${out}\n${err}")
endif()

# The sph command: --help and --version, and bad input refused with a named
# error on stderr, the exit code of its kind (cli_expect.cmake) and no run file.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
set(scene ${SRC}/scenes/impact-c1400.toml)

# Help and version.
expect_help("sph" "Usage: sph \\[OPTIONS\\] SUBCOMMAND.*run" ${SPH})
expect_help("sph run" "Usage: sph run \\[OPTIONS\\] SCENE.*--out.*--end.*--name.*--quiet.*--set" ${SPH} run)
execute_process(COMMAND ${SPH} --version RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^sph [0-9]")
  message(FATAL_ERROR "sph --version: exit ${rc}, printed '${out}'")
endif()

# Bad command line: 2.
expect_exit("no command" ${EXIT_USAGE} "subcommand is required" ${SPH})
expect_exit("unknown command" ${EXIT_USAGE} "unknown command 'plot'" ${SPH} plot)
expect_exit("no scene argument" ${EXIT_USAGE} "SCENE is required" ${SPH} run)
expect_exit("unknown option" ${EXIT_USAGE} "sph: unknown option '--fast'"
  ${SPH} run ${scene} --out ${WORK}/out --fast)
expect_exit("second scene" ${EXIT_USAGE} "unexpected argument"
  ${SPH} run ${scene} ${scene} --out ${WORK}/out)
expect_exit("missing option value" ${EXIT_USAGE} "--end needs a value"
  ${SPH} run ${scene} --out ${WORK}/out --end)
expect_exit("bad end" ${EXIT_USAGE} "sph: --end -1: expected a positive time in seconds"
  ${SPH} run ${scene} --out ${WORK}/out --end -1)
expect_exit("zero end" ${EXIT_USAGE} "--end 0: expected a positive time"
  ${SPH} run ${scene} --out ${WORK}/out --end 0)
expect_exit("zero threads" ${EXIT_USAGE} "--threads 0: expected 1 to 1024"
  ${SPH} run ${scene} --out ${WORK}/out --threads 0)
expect_exit("threads not a number" ${EXIT_USAGE} "--threads"
  ${SPH} run ${scene} --out ${WORK}/out --threads two)
expect_exit("end not a number" ${EXIT_USAGE} "--end 1ms: expected a positive time"
  ${SPH} run ${scene} --out ${WORK}/out --end 1ms)
expect_exit("infinite end" ${EXIT_USAGE} "--end inf: expected a positive time in seconds, at most 1e3"
  ${SPH} run ${scene} --out ${WORK}/out --end inf)
expect_exit("end beyond the scene limit" ${EXIT_USAGE} "--end 1e400: expected a positive time"
  ${SPH} run ${scene} --out ${WORK}/out --end 1e400)
expect_exit("hexadecimal end" ${EXIT_USAGE} "--end 0x10: expected a positive time"
  ${SPH} run ${scene} --out ${WORK}/out --end 0x10)
expect_exit("malformed override" ${EXIT_USAGE} "override 'sph.d0': expected table.key=value"
  ${SPH} run ${scene} --out ${WORK}/out --set sph.d0)
expect_exit("override value not TOML" ${EXIT_USAGE} "override 'sph.boundary=mirror': value is not TOML"
  ${SPH} run ${scene} --out ${WORK}/out --set sph.boundary=mirror)

# Bad scene: 3.
expect_exit("missing file" ${EXIT_BAD_SCENE} "sph: scene error: .*no-such.toml: cannot open"
  ${SPH} run ${WORK}/no-such.toml --out ${WORK}/out)
file(WRITE ${WORK}/bad.toml "[geometry]\nh0 = 0.5\nv0 = 10.0\nL = 4.0\n[fluid]\nrho0 = 1000.0\nc0 = -5.0\n[run]\nend_time = 1e-3\n[probes]\nheights = [0.01]\n")
expect_exit("bad value" ${EXIT_BAD_SCENE} "bad.toml: \\[fluid\\] c0 = -5: out of range"
  ${SPH} run ${WORK}/bad.toml --out ${WORK}/out)
file(WRITE ${WORK}/syntax.toml "[geometry\nh0 = 0.5\n")
expect_exit("TOML syntax" ${EXIT_BAD_SCENE} "syntax.toml.*TOML syntax error"
  ${SPH} run ${WORK}/syntax.toml --out ${WORK}/out)
expect_exit("bad override" ${EXIT_BAD_SCENE} "\\[sph\\] boundary"
  ${SPH} run ${scene} --out ${WORK}/out --set "sph.boundary=\"mirror\"")
expect_exit("unknown key" ${EXIT_BAD_SCENE} "\\[sph\\] nope: unknown key"
  ${SPH} run ${scene} --out ${WORK}/out --set sph.nope=1)
expect_refused("override, unknown table" ${EXIT_BAD_SCENE}
  "sph: scene error: .*impact-c1400.toml \\(with --set overrides\\): \\[nope\\]: unknown table \\(allowed: .*sph.*\\)"
  ${SPH} run ${scene} --out ${WORK}/out --set nope.d0=0.05)
expect_refused("threads out of range" ${EXIT_BAD_SCENE}
  "\\[sph\\] threads = -1: out of range, allowed \\[0, 1024\\]"
  ${SPH} run ${scene} --out ${WORK}/out --set sph.threads=-1)
expect_refused("threads not an integer" ${EXIT_BAD_SCENE} "\\[sph\\] threads: must be an integer"
  ${SPH} run ${scene} --out ${WORK}/out --set sph.threads=2.5)
expect_refused("override value nan" ${EXIT_BAD_SCENE} "\\[sph\\] d0 = nan: out of range, allowed \\(0, "
  ${SPH} run ${scene} --out ${WORK}/out --set sph.d0=nan)

# A scene too large for the machine is refused before anything is built.
expect_exit("memory guard" ${EXIT_BAD_SCENE} "SPH particles need about .* GB, more than 80 % of the"
  ${SPH} run ${SRC}/scenes/impact-c1400.toml --out ${WORK}/out --set sph.d0=0.00005)
if(EXISTS ${WORK}/out)
  file(GLOB written ${WORK}/out/*)
  if(written)
    message(FATAL_ERROR "a refused run wrote files: ${written}")
  endif()
endif()

# A run that fails: 1 (its output folder cannot be made).
file(WRITE ${WORK}/a-file "")
expect_exit("run failure" ${EXIT_FAILED} "sph: error: .*a-file"
  ${SPH} run ${scene} --out ${WORK}/a-file/out --set sph.d0=0.05 --end 1e-5 --quiet)
# The same when --out is that regular file, and when the run file's name is
# taken by a folder; the file and the folder are left as they were.
expect_refused("out is a file" ${EXIT_FAILED} "sph: error: .*cannot create directories.*a-file"
  ${SPH} run ${scene} --out ${WORK}/a-file --set sph.d0=0.05 --end 1e-5 --quiet)
file(SIZE ${WORK}/a-file size)
if(IS_DIRECTORY ${WORK}/a-file OR NOT size EQUAL 0)
  message(FATAL_ERROR "out is a file: the run changed ${WORK}/a-file")
endif()
file(MAKE_DIRECTORY ${WORK}/taken/tiny.h5)
expect_refused("run file name taken" ${EXIT_FAILED} "sph: error: .*cannot create .*taken/tiny.h5"
  ${SPH} run ${scene} --out ${WORK}/taken --name tiny --set sph.d0=0.05 --end 1e-5 --quiet)
file(GLOB left ${WORK}/taken/tiny.h5/*)
if(NOT IS_DIRECTORY ${WORK}/taken/tiny.h5 OR left)
  message(FATAL_ERROR "run file name taken: the run changed ${WORK}/taken/tiny.h5")
endif()

# A good run of two steps: 0, the summary on stdout.
execute_process(COMMAND ${SPH} run ${scene} --out ${WORK}/ok --name tiny --set sph.d0=0.05 --end 1e-5 --quiet
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "run file .*tiny.h5" OR NOT EXISTS ${WORK}/ok/tiny.h5)
  message(FATAL_ERROR "good run: exit ${rc}:\n${out}\n${err}")
endif()

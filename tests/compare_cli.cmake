# The compare command: --help on the command and each subcommand, and bad
# input refused with a named error on stderr and the exit code of its kind
# (cli_expect.cmake); a refused report or summary writes no results.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)
set(scene ${SRC}/scenes/impact-c1400.toml)
# The sph command for real run files (-DSPH=...)
if(NOT SPH OR NOT EXISTS "${SPH}")
  message(FATAL_ERROR "no sph command at '${SPH}' (pass -DSPH=...)")
endif()

# Help.
expect_help("compare" "Usage: compare \\[OPTIONS\\] SUBCOMMAND.*report.*check.*summary.*metrics" ${COMPARE})
expect_help("compare report" "Usage: compare report \\[OPTIONS\\] SCENE.*--set.*--sph.*--foam.*--data.*--out.*--no-figures"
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
# A dam break against experiment needs the measurements (--data, the repository's data/).
set(dam ${SRC}/scenes/dambreak-lobovsky.toml)
expect_refused("experiment without --data" ${EXIT_BAD_INPUT}
  "dambreak-lobovsky.toml: \\[experiment\\] name = \"lobovsky\": its measurements need --data DIR"
  ${COMPARE} report ${dam} --out ${WORK}/out-experiment)
file(MAKE_DIRECTORY ${WORK}/no-data)
expect_refused("experiment data missing" ${EXIT_BAD_INPUT}
  "no-data/lobovsky2014_H300_sensor2_percentiles_aquagpusph.csv: cannot open"
  ${COMPARE} report ${dam} --data ${WORK}/no-data --out ${WORK}/out-experiment)

# SPH run files made by the sph command on the scene at d0 = 0.05 m (a few
# steps, well under a second): a good one, one whose [checks] stop it, and
# broken copies of the good one.
set(tiny --set sph.d0=0.05)
execute_process(COMMAND ${SPH} run ${scene} ${tiny} --end 1e-5 --quiet --out ${WORK}/runs --name good
  RESULT_VARIABLE rc ERROR_VARIABLE err)
execute_process(COMMAND ${COMPARE} metrics ${scene} ${tiny} --sph ${WORK}/runs/good.h5
  RESULT_VARIABLE rc2 OUTPUT_VARIABLE out ERROR_VARIABLE err2)
if(NOT rc EQUAL ${EXIT_OK} OR NOT rc2 EQUAL ${EXIT_OK} OR NOT out MATCHES "good.h5")
  message(FATAL_ERROR "good run and its metrics: exit ${rc} and ${rc2}:\n${err}\n${err2}")
endif()
execute_process(COMMAND ${SPH} run ${scene} ${tiny} --set checks.density_max=1.001 --end 2e-4 --quiet
                        --out ${WORK}/runs --name failed
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXIT_FAILED} OR NOT EXISTS ${WORK}/runs/failed.h5)
  message(FATAL_ERROR "a run stopped by its checks: exit ${rc}, expected ${EXIT_FAILED} and a run file:\n${err}")
endif()
set(why "failed: step [0-9]+, ST [0-9.e+-]+ s: particle [0-9]+ at .* m: density [0-9.]+ rho0 outside \\[0.8, 1.001\\] rho0")
expect_refused("report, run stopped by its checks" ${EXIT_BAD_INPUT}
  "compare: .*runs/failed.h5: run is not complete \\(status: ${why}"
  ${COMPARE} report ${scene} ${tiny} --sph ${WORK}/runs/failed.h5 --out ${WORK}/out-failed)
expect_refused("metrics, run stopped by its checks" ${EXIT_BAD_INPUT}
  "compare: .*runs/failed.h5: run is not complete \\(status: ${why}"
  ${COMPARE} metrics ${scene} ${tiny} --sph ${WORK}/runs/failed.h5)
# Cut to half its size (a copy that stopped part way) and to its first 1000
# bytes (within the file's metadata).
file(SIZE ${WORK}/runs/good.h5 size)
math(EXPR half "${size} / 2")
execute_process(COMMAND head -c ${half} ${WORK}/runs/good.h5 OUTPUT_FILE ${WORK}/runs/half.h5 RESULT_VARIABLE rc)
execute_process(COMMAND head -c 1000 ${WORK}/runs/good.h5 OUTPUT_FILE ${WORK}/runs/head.h5 RESULT_VARIABLE rc2)
file(SIZE ${WORK}/runs/half.h5 size_half)
if(NOT rc EQUAL 0 OR NOT rc2 EQUAL 0 OR NOT size_half EQUAL half)
  message(FATAL_ERROR "could not cut ${WORK}/runs/good.h5 (size ${size})")
endif()
expect_refused("report, run file cut to half" ${EXIT_BAD_INPUT}
  "compare: .*runs/half.h5: .*not a readable HDF5 file \\(truncated or corrupt\\?\\)"
  ${COMPARE} report ${scene} ${tiny} --sph ${WORK}/runs/half.h5 --out ${WORK}/out-half)
expect_refused("metrics, run file cut to half" ${EXIT_BAD_INPUT} "compare: .*runs/half.h5: .*truncated or corrupt"
  ${COMPARE} metrics ${scene} ${tiny} --sph ${WORK}/runs/half.h5)
expect_refused("report, run file cut to 1000 bytes" ${EXIT_BAD_INPUT} "compare: .*runs/head.h5: .*truncated or corrupt"
  ${COMPARE} report ${scene} ${tiny} --sph ${WORK}/runs/head.h5 --out ${WORK}/out-head)
file(WRITE ${WORK}/runs/empty.h5 "")
expect_refused("report, empty run file" ${EXIT_BAD_INPUT}
  "compare: .*runs/empty.h5: .*not a readable HDF5 file"
  ${COMPARE} report ${scene} ${tiny} --sph ${WORK}/runs/empty.h5 --out ${WORK}/out-empty)
expect_refused("metrics, empty run file" ${EXIT_BAD_INPUT} "compare: .*runs/empty.h5: .*not a readable HDF5 file"
  ${COMPARE} metrics ${scene} ${tiny} --sph ${WORK}/runs/empty.h5)
expect_refused("metrics, run file is a folder" ${EXIT_BAD_INPUT} "compare: .*/runs: .*not a readable HDF5 file"
  ${COMPARE} metrics ${scene} ${tiny} --sph ${WORK}/runs)

# An OpenFOAM case folder as foam_case/Allrun leaves it, made by hand
# (foam_case/src/case_schema.hpp): COMPLETE, system/caseSettings and
# controlDict, and the function objects' files in postProcessing/<name>/0/,
# 1e-6 s steps to 1e-5 s with the wall probes every 5 steps at two heights
# (the scene's, by --set). Each row below breaks one thing in a copy.
set(foam_scene ${scene} "--set" "probes.heights=[0.01, 0.25]")
set(good ${WORK}/foam/good)
set(pp postProcessing)
file(WRITE ${good}/COMPLETE "CT 1.5 s\nranks 1\n")
file(WRITE ${good}/system/caseSettings
  "pAmb 100000;\ndeltaT 1e-06;\nendTime 1e-05;\nzThick 0.01;\nprobeEvery 5;\ncell 0.01;\n")
file(WRITE ${good}/system/controlDict "application compressibleInterFoam;\n")
file(WRITE ${good}/${pp}/wallProbes/0/p
  "# Probe 0 (4 0.01 0.005)\n# Probe 1 (4 0.25 0.005)\n#       Probe 0 1\n#        Time\n"
  "5e-06 1.1e+07 1.1e+07\n1e-05 1.1e+07 1.1e+07\n")
set(minmax "# Time field min location(min) max location(max)\n")
set(force "# Area : 0.001\n# Time Area areaIntegrate(p)\n")
set(volume "# Time volIntegrate(alpha.water)\n")
set(mass "# Time weightedVolIntegrate(alpha.water)\n")
foreach(i RANGE 1 10)
  string(APPEND minmax "${i}e-06 p 99000 (0 0 0.005) 1.1e+07 (4 0.01 0.005)\n")
  string(APPEND force "${i}e-06 0.001 55100\n")  # 55000 N gauge: less pAmb x 0.001 m2
  string(APPEND volume "${i}e-06 2e-05\n")
  string(APPEND mass "${i}e-06 0.02\n")
endforeach()
file(WRITE ${good}/${pp}/pressureMinMax/0/fieldMinMax.dat "${minmax}")
file(WRITE ${good}/${pp}/wallForce/0/surfaceFieldValue.dat "${force}")
file(WRITE ${good}/${pp}/waterVolume/0/volFieldValue.dat "${volume}")
file(WRITE ${good}/${pp}/waterMass/0/volFieldValue.dat "${mass}")
execute_process(COMMAND ${COMPARE} report ${foam_scene} --foam ${good} --out ${WORK}/foam-good --no-figures
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXIT_OK} OR NOT EXISTS ${WORK}/foam-good/tables.md)
  message(FATAL_ERROR "the hand-made OpenFOAM case: exit ${rc}:\n${out}\n${err}")
endif()
# foam_case(name): a fresh copy of the good case as ${WORK}/foam/name.
function(foam_case name)
  file(REMOVE_RECURSE ${WORK}/foam/${name})
  file(COPY ${good}/ DESTINATION ${WORK}/foam/${name})
endfunction()
# A case written before the wall force came from surfaceFieldValue holds the
# forces function object's pressure force: read as such, the same tables.
foam_case(forces-file)
file(REMOVE ${WORK}/foam/forces-file/${pp}/wallForce/0/surfaceFieldValue.dat)
set(legacy "# Time (total_x total_y total_z) (pressure_x pressure_y pressure_z)\n")
foreach(i RANGE 1 10)
  string(APPEND legacy "${i}e-06 (55000 0 0) (55000 0 0)\n")
endforeach()
file(WRITE ${WORK}/foam/forces-file/${pp}/wallForce/0/force.dat "${legacy}")
execute_process(COMMAND ${COMPARE} report ${foam_scene} --foam ${WORK}/foam/forces-file --out ${WORK}/foam-forces-file
  --no-figures RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXIT_OK})
  message(FATAL_ERROR "the hand-made case with the forces file: exit ${rc}:\n${out}\n${err}")
endif()
foreach(t IN ITEMS series_foam.csv wall_impulse.csv)
  file(READ ${WORK}/foam-good/${t} a)
  file(READ ${WORK}/foam-forces-file/${t} b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${t}: the forces file gives other figures than surfaceFieldValue's")
  endif()
endforeach()
# expect_foam_refused(label name pattern): report on case name exits 4 with
# stderr matching pattern and writes no results.
string(REGEX REPLACE "([][+.*?()^$|\\])" "\\\\\\1" work_re "${WORK}")
function(expect_foam_refused label name pattern)
  expect_refused("${label}" ${EXIT_BAD_INPUT} "compare: ${work_re}/foam/${name}/${pattern}"
    ${COMPARE} report ${foam_scene} --foam ${WORK}/foam/${name} --out ${WORK}/out-foam-${name})
endfunction()

foam_case(no-complete)
file(REMOVE ${WORK}/foam/no-complete/COMPLETE)
expect_foam_refused("OpenFOAM case without COMPLETE" no-complete "COMPLETE: missing, the run is not complete")
foam_case(complete-no-ct)
file(WRITE ${WORK}/foam/complete-no-ct/COMPLETE "ranks 1\n")
expect_foam_refused("OpenFOAM COMPLETE without CT" complete-no-ct "COMPLETE: no CT line")
foam_case(no-setting)
file(WRITE ${WORK}/foam/no-setting/system/caseSettings "pAmb 100000;\nendTime 1e-05;\nzThick 0.01;\n")
expect_foam_refused("OpenFOAM caseSettings without deltaT" no-setting "system/caseSettings: no number for deltaT")
foam_case(no-pp)
file(REMOVE_RECURSE ${WORK}/foam/no-pp/${pp})
expect_foam_refused("OpenFOAM case without postProcessing" no-pp "${pp}: missing folder")
foam_case(no-function)
file(REMOVE_RECURSE ${WORK}/foam/no-function/${pp}/waterMass)
expect_foam_refused("OpenFOAM function object folder missing" no-function "${pp}/waterMass: missing folder")
foam_case(no-file)
file(REMOVE ${WORK}/foam/no-file/${pp}/wallForce/0/surfaceFieldValue.dat)
expect_foam_refused("OpenFOAM postProcessing file missing" no-file
  "${pp}/wallForce/<start time>/surfaceFieldValue.dat: missing file")
foam_case(empty-file)
file(WRITE ${WORK}/foam/empty-file/${pp}/pressureMinMax/0/fieldMinMax.dat "")
expect_foam_refused("OpenFOAM postProcessing file empty" empty-file
  "${pp}/pressureMinMax/0/fieldMinMax.dat: no header line")
# Cut within its last line (no end of line), as a run killed mid-write.
foam_case(cut-mid-line)
file(WRITE ${WORK}/foam/cut-mid-line/${pp}/wallProbes/0/p
  "# Probe 0 (4 0.01 0.005)\n# Probe 1 (4 0.25 0.005)\n#       Probe 0 1\n#        Time\n"
  "5e-06 1.1e+07 1.1e+07\n1e-05 1.1e+")
expect_foam_refused("OpenFOAM postProcessing file cut mid-line" cut-mid-line
  "${pp}/wallProbes/0/p:6: line cut short \\(no end of line\\)")
foam_case(short-row)
string(REPLACE "8e-06 0.001 55100\n" "8e-06 0.001\n" short "${force}")
file(WRITE ${WORK}/foam/short-row/${pp}/wallForce/0/surfaceFieldValue.dat "${short}")
expect_foam_refused("OpenFOAM postProcessing row short of values" short-row
  "${pp}/wallForce/0/surfaceFieldValue.dat:10: 2 values, expected 3")
foam_case(bad-value)
string(REPLACE "3e-06 2e-05\n" "3e-06 2e-0S\n" bad "${volume}")
file(WRITE ${WORK}/foam/bad-value/${pp}/waterVolume/0/volFieldValue.dat "${bad}")
expect_foam_refused("OpenFOAM postProcessing malformed value" bad-value
  "${pp}/waterVolume/0/volFieldValue.dat:4: malformed value '2e-0S'")
# Whole lines missing at the end: the series stops before endTime.
foam_case(stops-short)
string(REGEX REPLACE "4e-06 .*" "" short "${minmax}")
file(WRITE ${WORK}/foam/stops-short/${pp}/pressureMinMax/0/fieldMinMax.dat "${short}")
expect_foam_refused("OpenFOAM series that stops short" stops-short
  "${pp}/pressureMinMax: truncated, ends at t = 3e-06 s, the run's endTime is 1e-05 s")
expect_exit("results folder without its scene" ${EXIT_BAD_INPUT} "empty/scene.toml: missing"
  ${COMPARE} check --tolerances ${SRC}/scenes/targets.toml ${WORK}/empty)
file(MAKE_DIRECTORY ${WORK}/no-tables)
configure_file(${SRC}/tests/foam/coarse.toml ${WORK}/no-tables/scene.toml COPYONLY)
expect_exit("missing tables" ${EXIT_BAD_INPUT} "very_short.csv: cannot open"
  ${COMPARE} check --tolerances ${SRC}/scenes/targets.toml ${WORK}/no-tables)
expect_exit("missing tolerance file" ${EXIT_BAD_INPUT} "no-such-tol.toml"
  ${COMPARE} check --tolerances ${WORK}/no-such-tol.toml ${WORK})
file(WRITE ${WORK}/bad-tol.toml "[nope]\nsph = 0.1\n")
expect_exit("bad tolerance file" ${EXIT_BAD_INPUT} "bad-tol.toml: unknown table \\[nope\\]"
  ${COMPARE} check --tolerances ${WORK}/bad-tol.toml ${WORK})
expect_exit("summary of a folder without its scene" ${EXIT_BAD_INPUT} "empty/scene.toml: missing"
  ${COMPARE} summary ${WORK}/empty --out ${WORK}/summary)
expect_exit("summary without tables" ${EXIT_BAD_INPUT} "very_short.csv: cannot open"
  ${COMPARE} summary ${WORK}/no-tables --out ${WORK}/summary)

if(EXISTS ${WORK}/out OR EXISTS ${WORK}/summary/REPORT.md)
  message(FATAL_ERROR "a refused command wrote results")
endif()

# compare check on a table: 0 within the tolerance, 1 naming the row outside.
file(MAKE_DIRECTORY ${WORK}/tables)
configure_file(${SRC}/tests/foam/coarse.toml ${WORK}/tables/scene.toml COPYONLY)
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

# Bad tolerance files: 4, naming the file, the key and the value, and the
# allowed range where there is one; refused before any table is read, with
# nothing printed on stdout (no comparisons claimed).
file(WRITE ${WORK}/tables/wall_agreement.csv "c0,pair,window,rms_rel,peak_rel\n1400,sph-acoustic,plateau,0.01,0.02\n")
set(tol ${WORK}/tolerances)
set(range "allowed \\(0, 1\\], a fraction of p_J")
# expect_tol_refused(label name content pattern): check with tolerance file
# name holding content exits 4, stderr "compare: <file>: <pattern>".
function(expect_tol_refused label name content pattern)
  file(WRITE ${tol}/${name} "${content}")
  expect_refused("${label}" ${EXIT_BAD_INPUT} "compare: [^\n]*tolerances/${name}${pattern}"
    ${COMPARE} check --tolerances ${tol}/${name} ${WORK}/tables)
endfunction()
expect_tol_refused("tolerance negative" negative.toml "[very_short]\nsph = -0.1\n"
  ": \\[very_short\\] sph = -0.1: out of range, ${range}")
expect_tol_refused("tolerance zero" zero.toml "[very_short]\nfoam = 0.0\n"
  ": \\[very_short\\] foam = 0: out of range, ${range}")
expect_tol_refused("tolerance above 1" above-one.toml "[very_short]\nsph-foam = 5\n"
  ": \\[very_short\\] sph-foam = 5: out of range, ${range}")
expect_tol_refused("tolerance nan" nan.toml "[very_short]\nsph = nan\n"
  ": \\[very_short\\] sph = nan: out of range, ${range}")
expect_tol_refused("tolerance inf" inf.toml "[very_short]\nsph = inf\n"
  ": \\[very_short\\] sph = inf: out of range, ${range}")
expect_tol_refused("tolerance a string" string.toml "[very_short]\nsph = \"0.1\"\n"
  ": \\[very_short\\] sph = \"0.1\": must be a number, ${range}")
expect_tol_refused("pair tolerance negative" pair-negative.toml "[wall_agreement.plateau]\nsph-acoustic = { rms = -0.05 }\n"
  ": \\[wall_agreement.plateau\\] sph-acoustic.rms = -0.05: out of range, ${range}")
expect_tol_refused("pair tolerance a string" pair-string.toml "[wall_agreement.plateau]\nsph-acoustic = { peak = \"high\" }\n"
  ": \\[wall_agreement.plateau\\] sph-acoustic.peak = \"high\": must be a number, ${range}")
expect_tol_refused("pair tolerance not a table" pair-number.toml "[wall_agreement.plateau]\nsph-acoustic = 0.05\n"
  ": \\[wall_agreement.plateau\\] sph-acoustic = 0.05: must be \\{ rms = \\.\\.\\., peak = \\.\\.\\. \\}")
expect_tol_refused("tolerance table not a table" not-table.toml "very_short = 0.05\n"
  ": very_short = 0.05: must be a table \\[very_short\\]")
expect_tol_refused("unknown key in [very_short]" unknown-key.toml "[very_short]\nsph = 0.1\nsfph = 0.1\n"
  ": \\[very_short\\] sfph: unknown key \\(allowed: sph, foam, sph-foam, st\\)")
expect_tol_refused("unknown key in a pair" unknown-pair-key.toml "[wall_agreement.plateau]\nsph-acoustic = { rms = 0.05, mean = 0.01 }\n"
  ": \\[wall_agreement.plateau\\] sph-acoustic.mean: unknown key \\(allowed: rms, peak\\)")
expect_tol_refused("st not positive" st.toml "[very_short]\nst = [3e-4, -5e-4]\nsph = 0.1\n"
  ": \\[very_short\\] st: -0.0005: must be a positive time \\[s\\]")
expect_tol_refused("TOML syntax error" syntax.toml "[very_short]\nsph = 0.1\n[wall_agreement.plateau\n"
  ":3:[0-9]+: TOML syntax error: ")
expect_tol_refused("empty tolerance file" empty.toml ""
  ": no tolerances \\(expected \\[very_short\\] .* and/or \\[wall_agreement.<window>\\]")
expect_tol_refused("tolerance table without tolerances" st-only.toml "[very_short]\nst = [3e-4]\n"
  ": \\[very_short\\]: no tolerance \\(expected sph, foam and/or sph-foam\\)")
expect_tol_refused("pair without tolerances" pair-empty.toml "[wall_agreement.plateau]\nsph-acoustic = {}\n"
  ": \\[wall_agreement.plateau\\] sph-acoustic: no tolerance \\(expected rms and/or peak\\)")
file(MAKE_DIRECTORY ${tol}/folder.toml)
expect_refused("tolerance file is a folder" ${EXIT_BAD_INPUT} "compare: .*tolerances/folder.toml: a folder, not a tolerance file"
  ${COMPARE} check --tolerances ${tol}/folder.toml ${WORK}/tables)
# The edge of the range passes: a tolerance of 1 holds a 10 % error.
file(WRITE ${tol}/one.toml "[very_short]\nsph = 1\n[wall_agreement.plateau]\nsph-acoustic = { rms = 1, peak = 1.0 }\n")
execute_process(COMMAND ${COMPARE} check --tolerances ${tol}/one.toml ${WORK}/tables
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXIT_OK} OR NOT out MATCHES "3 comparisons, 0 outside")
  message(FATAL_ERROR "check with tolerances of 1: exit ${rc}:\n${out}\n${err}")
endif()

# The study command and ./Allrun --study on bad input: a named error on
# stderr and the exit code of its kind (cli_expect.cmake); nothing runs.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)

expect_exit("no plan" ${EXIT_USAGE} "--plan is required" ${STUDY} --out ${WORK}/out)
expect_exit("missing plan file" ${EXIT_BAD_INPUT} "study: .*/nowhere.toml: TOML error"
  ${STUDY} --plan ${WORK}/nowhere.toml --out ${WORK}/out)
expect_exit("no threads" ${EXIT_USAGE} "--threads: Value 0 not in range"
  ${STUDY} --plan ${SRC}/bench/study.toml --out ${WORK}/out --threads 0 --dry-run)
expect_exit("no cores" ${EXIT_USAGE} "--cores: Value -2 not in range"
  ${STUDY} --plan ${SRC}/bench/study.toml --out ${WORK}/out --cores -2 --dry-run)
# bad_plan(label pattern text): a plan with a budget and the given text is refused
function(bad_plan label pattern text)
  file(WRITE ${WORK}/${label}.toml "[budget]\nfull_s = 10\nquick_s = 5\n${text}")
  expect_exit("${label}" ${EXIT_BAD_INPUT} "${pattern}" ${STUDY} --plan ${WORK}/${label}.toml --out ${WORK}/out --dry-run)
endfunction()
set(ok_group "[[group]]\nname = \"g\"\nscene = \"${SRC}/scenes/impact-c1400.toml\"\nterm = \"short\"\nkind = \"trade\"\n")
bad_plan(no_groups "no \\[\\[group\\]\\]" "")
bad_plan(bad_solver "group 'g': solver must be \"sph\" or \"foam\"" "${ok_group}solver = \"lbm\"\nknob = \"sph.d0\"\nvalues = [0.01]\n")
bad_plan(bad_term "group 'g': term must be" "[[group]]\nname = \"g\"\nsolver = \"sph\"\nscene = \"${SRC}/scenes/impact-c1400.toml\"\nterm = \"forever\"\nkind = \"trade\"\nknob = \"sph.d0\"\nvalues = [0.01]\n")
bad_plan(no_scene "group 'g': no scene file" "[[group]]\nname = \"g\"\nsolver = \"sph\"\nscene = \"nowhere.toml\"\nterm = \"short\"\nkind = \"trade\"\nknob = \"sph.d0\"\nvalues = [0.01]\n")
bad_plan(no_values "group 'g': neither values nor variants" "${ok_group}solver = \"sph\"\n")
file(WRITE ${WORK}/no_budget.toml "${ok_group}solver = \"sph\"\nknob = \"sph.d0\"\nvalues = [0.01]\n")
expect_exit("no budget" ${EXIT_BAD_INPUT} "\\[budget\\] full_s missing or not positive"
  ${STUDY} --plan ${WORK}/no_budget.toml --out ${WORK}/out --dry-run)
# A scene key the scene refuses: the run is listed as refused, nothing fails
file(WRITE ${WORK}/refused.toml "[budget]\nfull_s = 10\nquick_s = 5\n${ok_group}solver = \"sph\"\nknob = \"sph.cfl\"\nvalues = [3.0]\n")
execute_process(COMMAND ${STUDY} --plan ${WORK}/refused.toml --out ${WORK}/out --dry-run
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "sph.cfl=3 +sph +0 s +refused by the scene")
  message(FATAL_ERROR "refused scene key: exit ${rc}; stdout:\n${out}\nstderr:\n${err}")
endif()

# ./Allrun: the study's options apart from the scenes' (refused before any set-up)
expect_exit("Allrun --budget without --study" ${EXIT_USAGE} "--budget applies to --study only" ${SRC}/Allrun --budget 5)
expect_exit("Allrun --study with --scene" ${EXIT_USAGE} "--scene, --rerun and --sph-only do not apply"
  ${SRC}/Allrun --study --scene ${SRC}/scenes/impact-c1400.toml)

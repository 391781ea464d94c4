# Helpers of the command-line tests (cmake -P scripts), and the exit codes
# every command uses (scene/include/impact/scene/exit_codes.hpp):
set(EXIT_OK 0)         # success
set(EXIT_FAILED 1)     # a run or computation failed (solver error, a failed compare check)
set(EXIT_USAGE 2)      # bad command line
set(EXIT_BAD_SCENE 3)  # bad scene (scene::SceneError)
set(EXIT_BAD_INPUT 4)  # bad input data (a reader error)

# The header says the same.
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/../scene/include/impact/scene/exit_codes.hpp _codes
     REGEX "constexpr int kExit")
set(_want "kExitOk=0;kExitFailed=1;kExitUsage=2;kExitBadScene=3;kExitBadInput=4")
set(_got "")
foreach(_line IN LISTS _codes)
  if(_line MATCHES "(kExit[A-Za-z]+) = ([0-9]+);")
    list(APPEND _got "${CMAKE_MATCH_1}=${CMAKE_MATCH_2}")
  endif()
endforeach()
if(NOT _got STREQUAL _want)
  message(FATAL_ERROR "exit_codes.hpp holds ${_got}, expected ${_want}")
endif()

# expect_exit(label code pattern command...): the command exits with code and
# its stderr matches pattern.
function(expect_exit label code pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${code}")
    message(FATAL_ERROR "${label}: exit ${rc}, expected ${code}; stderr:\n${err}")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${label}: stderr does not match '${pattern}':\n${err}")
  endif()
  message(STATUS "${label}: exit ${rc}: ${err}")
  set(EXPECT_STDOUT "${out}" PARENT_SCOPE)  # for expect_refused
endfunction()

# expect_failure(label pattern command...): a non-zero exit, stderr matching pattern.
function(expect_failure label pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${label}: expected a non-zero exit")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${label}: stderr does not match '${pattern}':\n${err}")
  endif()
  message(STATUS "${label}: exit ${rc}: ${err}")
endfunction()

# expect_help(label pattern command...): `command --help` exits 0 and prints
# the usage, matching pattern, on stdout and nothing on stderr.
function(expect_help label pattern)
  execute_process(COMMAND ${ARGN} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${label}: --help exited ${rc}:\n${err}")
  endif()
  if(NOT out MATCHES "Usage: " OR NOT out MATCHES "${pattern}")
    message(FATAL_ERROR "${label}: --help does not print the usage ('${pattern}'):\n${out}")
  endif()
  if(NOT err STREQUAL "")
    message(FATAL_ERROR "${label}: --help wrote to stderr:\n${err}")
  endif()
  message(STATUS "${label}: --help ok")
endfunction()

# expect_refused(label code pattern command...): as expect_exit, and the
# refused command claims no result: nothing on stdout (where a good run prints
# its summary) and, when it has an --out DIR, no run file (.h5, .xmf), table
# (.csv, .md) or figure (.png) in DIR.
function(expect_refused label code pattern)
  expect_exit("${label}" "${code}" "${pattern}" ${ARGN})
  set(out "${EXPECT_STDOUT}")
  if(NOT out STREQUAL "")
    message(FATAL_ERROR "${label}: a refused command printed on stdout:\n${out}")
  endif()
  list(FIND ARGN "--out" i)
  list(LENGTH ARGN n)
  math(EXPR i "${i} + 1")
  if(i GREATER 0 AND i LESS n)
    list(GET ARGN ${i} dir)
    file(GLOB_RECURSE written "${dir}/*.h5" "${dir}/*.xmf" "${dir}/*.csv" "${dir}/*.md" "${dir}/*.png")
    if(written)
      message(FATAL_ERROR "${label}: a refused command wrote results: ${written}")
    endif()
  endif()
endfunction()

# expect_failure(label pattern command...): the command exits non-zero and its
# stderr matches pattern. Shared by the command-line tests (cmake -P scripts).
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

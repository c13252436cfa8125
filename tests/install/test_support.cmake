# Purpose: helpers of the install and Debian package test scripts: run a command (its
# output in run_output, a failure fatal with the output shown) and compare texts.

# run(NAME COMMAND ...): runs the command, stdout and stderr together in run_output.
macro(run name)
  execute_process(${ARGN} RESULT_VARIABLE run_result OUTPUT_VARIABLE run_output ERROR_VARIABLE run_output)
  if(NOT run_result EQUAL 0)
    message(FATAL_ERROR "${name} failed (${run_result}):\n${run_output}")
  endif()
endmacro()

function(expect_equal actual expected what)
  if(NOT actual STREQUAL expected)
    message(FATAL_ERROR "${what}: got '${actual}', expected '${expected}'")
  endif()
endfunction()

function(expect_in text part what)
  string(FIND "${text}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: '${part}' not in:\n${text}")
  endif()
endfunction()

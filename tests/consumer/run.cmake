# run(<what> COMMAND ... [execute_process options]): runs a command in a cmake -P script and
# stops the script, naming <what>, when it exits non-zero. A macro, so output variables land
# in the caller's scope.
macro(run what)
  execute_process(${ARGN} RESULT_VARIABLE run_rc)
  if(NOT run_rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${run_rc})")
  endif()
endmacro()

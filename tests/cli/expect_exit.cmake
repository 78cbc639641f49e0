# Runs EXE with ARGS (a ;-list) and checks the exit code CODE and that the output matches REGEX.
# The run writes into OUT unless ARGS ask for help or the version or name their own --out.
file(REMOVE_RECURSE "${OUT}")
if(ARGS MATCHES "--help|--version|--out")
  execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
else()
  execute_process(COMMAND ${EXE} ${ARGS} --out ${OUT}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
endif()
string(REPLACE "\n" " " all "${out} ${err}")
if(NOT rc EQUAL CODE)
  message(FATAL_ERROR "exit code ${rc}, expected ${CODE}; output: ${all}")
endif()
if(NOT all MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match '${REGEX}': ${all}")
endif()
message(STATUS "exit ${rc}: ${all}")

# Runs fracas on PRM with Interfaces/Glue law = COUPLING and the EXTRA
# arguments into OUT, then check.py CHECK_ARGS on OUT.
execute_process(COMMAND ${FRACAS} ${PRM} --set "Interfaces/Glue law=${COUPLING}" ${EXTRA} --output ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fracas failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CHECK} ${CHECK_ARGS} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check failed")
endif()

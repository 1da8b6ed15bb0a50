# A bad script: exit non-zero, the message names file and line, and no journal is left behind.
execute_process(COMMAND ${CLI} record --script ${SCRIPT} --out ${OUT}
                ERROR_VARIABLE err RESULT_VARIABLE rc)
if(rc EQUAL 0)
  message(FATAL_ERROR "record accepted a bad script")
endif()
if(NOT err MATCHES "bad_script.txt:2: unknown pen action 'wobble'")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "a journal was written for a bad script")
endif()

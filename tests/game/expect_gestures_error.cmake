# A bad strokes file: `gestures train` exits 1, names the file and line, and writes no set.
execute_process(COMMAND ${CLI} gestures train --data ${DATA} --out ${OUT}
                ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "gestures train gave exit code ${rc} for a bad file")
endif()
if(NOT err MATCHES "bad_strokes.jsonl:2: point 1: expected \\[x, y, t_ms\\]")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "a gesture set was written for a bad file")
endif()

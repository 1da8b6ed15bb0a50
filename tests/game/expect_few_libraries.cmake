# `sketchstage verify` of a short journal loads no GL, window or image library: at most 40 shared
# objects (the program included), counted by the dynamic loader itself (LD_DEBUG=files says
# "calling init" once for each object it starts, dlopen'd ones too).
# cmake -DCLI=sketchstage -DDIR=folder -P expect_few_libraries.cmake
file(MAKE_DIRECTORY ${DIR})
file(WRITE ${DIR}/short.txt "at 0 pen down 100 100\nat 30 pen move 200 150\nat 59 pen up 200 150\n")
execute_process(COMMAND ${CLI} record --script ${DIR}/short.txt --out ${DIR}/short.ssrec RESULT_VARIABLE failed OUTPUT_QUIET)
if(failed)
  message(FATAL_ERROR "record failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files ${CLI} verify ${DIR}/short.ssrec
                RESULT_VARIABLE failed OUTPUT_QUIET ERROR_VARIABLE trace)
if(failed)
  message(FATAL_ERROR "verify failed: ${trace}")
endif()
string(REGEX MATCHALL "calling init: [^\n]*" inits "${trace}")
list(LENGTH inits count)
if(count GREATER 40 OR count EQUAL 0)
  string(REPLACE ";" "\n" listed "${inits}")
  message(FATAL_ERROR "verify loaded ${count} shared objects (at most 40 wanted):\n${listed}")
endif()
message(STATUS "verify loaded ${count} shared objects")

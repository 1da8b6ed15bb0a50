# With no display, `draw` fails with a message naming the cause and leaves no journal behind.
file(REMOVE ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${CLI} draw --record ${OUT}
                ERROR_VARIABLE err RESULT_VARIABLE rc)
if(rc EQUAL 0)
  message(FATAL_ERROR "draw succeeded with no display")
endif()
if(NOT err MATCHES "cannot start GLFW")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "an empty journal was left behind at ${OUT}")
endif()

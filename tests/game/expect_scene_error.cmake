# A malformed scene: exit non-zero with one line naming the file and the JSON pointer of the fault.
execute_process(COMMAND ${CLI} scene check ${SCENE} ERROR_VARIABLE err RESULT_VARIABLE rc)
if(rc EQUAL 0)
  message(FATAL_ERROR "scene check accepted a node cycle")
endif()
if(NOT err MATCHES "cyclic.gltf: /nodes/[01]: is its own ancestor \\(the node hierarchy has a cycle\\)\n$")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()

# `sketchstage scene render` writes a PNG of the requested size; a viewpoint the scene lacks is one
# line naming the file and the count, exit 1, and no file.
file(REMOVE ${DIR}/frame.png ${DIR}/none.png)
execute_process(COMMAND ${CLI} scene render ${SCENE} --out ${DIR}/frame.png --size 160x90 --viewpoint 1 --hud "mode: present"
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "scene render failed: ${rc}")
endif()
if(NOT out MATCHES "demo_site.gltf: viewpoint 1 'overview' rendered 160x90 to ")
  message(FATAL_ERROR "unexpected summary: ${out}")
endif()
file(READ ${DIR}/frame.png header LIMIT 24 HEX)
# The PNG signature, then the IHDR chunk's width 160 (0xa0) and height 90 (0x5a).
if(NOT header MATCHES "^89504e470d0a1a0a0000000d49484452000000a00000005a$")
  message(FATAL_ERROR "not a 160x90 PNG: ${header}")
endif()
execute_process(COMMAND ${CLI} scene render ${SCENE} --out ${DIR}/none.png --viewpoint 9
                ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a missing viewpoint gave exit ${rc}")
endif()
if(NOT err MATCHES "demo_site.gltf: --viewpoint 9: the scene has 4 viewpoints \\(0 to 3, a name, or auto\\)\n$")
  message(FATAL_ERROR "unexpected message: ${err}")
endif()
if(EXISTS ${DIR}/none.png)
  message(FATAL_ERROR "a failed render wrote a file")
endif()
# `sketchstage render` is the same command; a .exr name gives 32-bit float OpenEXR.
file(REMOVE ${DIR}/frame.exr)
execute_process(COMMAND ${CLI} render ${SCENE} --out ${DIR}/frame.exr --size 160x90 --viewpoint 1
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "rendered 160x90 to .*frame.exr \\(OpenEXR, linear float\\)")
  message(FATAL_ERROR "render to EXR failed (${rc}): ${out}")
endif()
file(READ ${DIR}/frame.exr magic LIMIT 4 HEX)
if(NOT magic STREQUAL "762f3101")
  message(FATAL_ERROR "not an OpenEXR file: ${magic}")
endif()

# GL loader, GPU resource handles, canvas fitting and image files. No window system and no GL
# library: every GL entry point comes through the loader from whichever context is current.
add_library(sketchstage_gfx STATIC
  gl.cpp
  image.cpp
  readback.cpp
  canvas_fit.cpp
  shader_program.cpp
  image_io.cpp
  float_target.cpp
  multisample_target.cpp
  software_renderer.cpp
)
target_link_libraries(sketchstage_gfx PUBLIC sketchstage_engine PRIVATE ${CMAKE_DL_LIBS})

# OpenImageIO in a module of its own, loaded on the first image read or written (image_codec.hpp):
# linked into the program, its 260 libraries cost every command a third of a second at start.
add_library(sketchstage_image_codec MODULE image_codec_oiio.cpp)
target_link_libraries(sketchstage_image_codec PRIVATE sketchstage_flags OpenImageIO::OpenImageIO)
set_target_properties(sketchstage_image_codec PROPERTIES CXX_VISIBILITY_PRESET hidden)
# Made where an install puts it, relative to the build tree's top (engine/core/program_files.hpp).
set_target_properties(sketchstage_image_codec PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/sketchstage)
add_dependencies(sketchstage_gfx sketchstage_image_codec)

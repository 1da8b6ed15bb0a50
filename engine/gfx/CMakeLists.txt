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
add_dependencies(sketchstage_gfx sketchstage_image_codec)
target_compile_definitions(sketchstage_gfx PRIVATE SKETCHSTAGE_IMAGE_CODEC_BUILD_PATH="$<TARGET_FILE:sketchstage_image_codec>")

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
target_link_libraries(sketchstage_gfx
  PUBLIC sketchstage_engine
  PRIVATE OpenImageIO::OpenImageIO)

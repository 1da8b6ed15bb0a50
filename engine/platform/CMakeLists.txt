# Window (GLFW) and headless (OSMesa) contexts. GLFW loads libGL itself at run time; OSMesa is
# its own library. The GL loader is filled from the context's get-proc-address, never by
# linking GL symbols, so the two can live in one process.
add_library(sketchstage_platform STATIC
  current_context.cpp
  headless_context.cpp
  glfw_input.cpp
  glfw_window.cpp
)
target_link_libraries(sketchstage_platform
  PUBLIC sketchstage_gfx sketchstage_engine
  PRIVATE glfw PkgConfig::OSMESA)

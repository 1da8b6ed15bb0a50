# Read-only rendering of the World: strokes and the pointer.
add_library(sketchstage_render STATIC
  stroke_geometry.cpp
  stroke_renderer.cpp
  finished_stroke_cache.cpp
)
target_link_libraries(sketchstage_render PUBLIC sketchstage_gfx sketchstage_engine)

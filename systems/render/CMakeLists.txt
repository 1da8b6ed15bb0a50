# Read-only rendering of the World: strokes, the studio's contour and overlays, the pointer.
add_library(sketchstage_render STATIC
  stroke_geometry.cpp
  stroke_renderer.cpp
  finished_stroke_cache.cpp
  stroke_font.cpp
  studio_overlay.cpp
)
target_link_libraries(sketchstage_render PUBLIC sketchstage_gfx sketchstage_engine sketchstage_systems)

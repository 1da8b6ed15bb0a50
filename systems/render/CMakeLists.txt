# Read-only rendering of the World: strokes, the studio's contour and overlays, the pointer; the
# presentation site with its shadows and HUD line.
add_library(sketchstage_render STATIC
  stroke_geometry.cpp
  stroke_renderer.cpp
  finished_stroke_cache.cpp
  stroke_font.cpp
  studio_overlay.cpp
  shape_vertex_layout.cpp
  hud_line.cpp
  label_placement.cpp
  shown_geometry.cpp
  atmosphere.cpp
  light_frustum.cpp
  shadow_cascades.cpp
  scene_camera.cpp
  shadow_map.cpp
  texture_library.cpp
  surface_draws.cpp
  lit_programs.cpp
  scene_mesh_buffers.cpp
  instanced_draws.cpp
  mesh_edges.cpp
  edge_line_buffers.cpp
  scene_renderer.cpp
  scene_renderer_shadows.cpp
  camera_blend.cpp
  presentation_hud.cpp
  presentation_view.cpp
)
# Render reads components only: it links no simulation capability (tests/house_rules_test.cpp
# checks its includes too).
target_link_libraries(sketchstage_render PUBLIC sketchstage_gfx sketchstage_engine)

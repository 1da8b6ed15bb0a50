sketchstage_test(render_tests
  SOURCES
    stroke_geometry_test.cpp
    stroke_renderer_test.cpp
    finished_stroke_cache_test.cpp
    stroke_font_test.cpp
    studio_overlay_test.cpp
    shown_geometry_test.cpp
    light_frustum_test.cpp
    shadow_cascades_test.cpp
    scene_camera_test.cpp
    hud_line_test.cpp
    label_placement_test.cpp
    scene_mesh_buffers_test.cpp
    surface_draws_test.cpp
    lit_programs_test.cpp
    mesh_edges_test.cpp
    edge_line_buffers_test.cpp
    camera_blend_test.cpp
  LIBS sketchstage_render sketchstage_platform sketchstage_systems
  PROPERTIES LABELS render)

# The presentation site rendered headless (OSMesa), loaded through the game's scene reader.
sketchstage_test(scene_render_tests
  SOURCES
    scene_renderer_test.cpp
    scene_renderer_materials_test.cpp
    scene_renderer_styles_test.cpp
    scene_renderer_shadows_test.cpp
    presentation_view_test.cpp
  LIBS sketchstage_render sketchstage_platform sketchstage_scene sketchstage_session
  PROPERTIES LABELS render)

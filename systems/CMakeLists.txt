add_library(sketchstage_systems STATIC
  pointer/pointer_system.cpp
  strokes/stroke_capture_system.cpp
  history/history_system.cpp
  history/edit_history_ops.cpp
  contour/scalis_edge.cpp
  contour/skeleton_field.cpp
  contour/marching_lattice.cpp
  contour/marching_squares.cpp
  contour/contour_extraction.cpp
  contour/dirty_region.cpp
  contour/region_topology.cpp
  contour/contour_tracking.cpp
  contour/curvature_word.cpp
  contour/contour_system.cpp
  contour/contour_document.cpp
  contour/structuring.cpp
  contour/egg_guide.cpp
  contour/branch_joining.cpp
  contour/stroke_operator.cpp
  contour/carving.cpp
  contour/structuring_system.cpp
  contour/tool_system.cpp
  contour/studio_history_system.cpp
  contour/skeleton_history_ops.cpp
  contour/studio_view_system.cpp
  posture/characteristic_branch.cpp
  posture/beam_chain.cpp
  posture/rigid_details.cpp
  posture/posturing_system.cpp
  posture/ghost_contour_system.cpp
  posture/ghost_tracking.cpp
)
target_link_libraries(sketchstage_systems PUBLIC sketchstage_engine PRIVATE nlohmann_json::nlohmann_json)

add_subdirectory(render)

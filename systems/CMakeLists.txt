add_library(sketchstage_systems STATIC
  pointer/pointer_system.cpp
  strokes/stroke_capture_system.cpp
  history/history_system.cpp
  history/edit_history_ops.cpp
)
target_link_libraries(sketchstage_systems PUBLIC sketchstage_engine)

add_subdirectory(render)

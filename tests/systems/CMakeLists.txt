sketchstage_test(systems_tests
  SOURCES
    pointer/pointer_system_test.cpp
    strokes/stroke_capture_system_test.cpp
    strokes/eraser_long_session_test.cpp
    history/history_system_test.cpp
    history/edit_history_ops_test.cpp
    history/undo_list_test.cpp
    history/skeleton_history_ops_test.cpp
  LIBS sketchstage_systems)

add_subdirectory(render)
add_subdirectory(contour)
add_subdirectory(structuring)
add_subdirectory(studio)
add_subdirectory(posture)
add_subdirectory(recognition)
add_subdirectory(building)
add_subdirectory(camera)
add_subdirectory(presentation)
add_subdirectory(dispatch)
add_subdirectory(layout)
add_subdirectory(sun)

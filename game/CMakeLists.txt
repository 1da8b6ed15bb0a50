# The presentation site: glTF scenes read into buildings, scenery, viewpoints and the sun.
add_library(sketchstage_scene STATIC
  presentation/scene/auto_framing.cpp
  presentation/scene/scene_notices.cpp
  presentation/scene/building_settings.cpp
  presentation/scene/drawn_extras.cpp
  presentation/scene/extras_reader.cpp
  presentation/scene/site_settings.cpp
  presentation/scene/scene_materials.cpp
  presentation/scene/presentation_scene.cpp
  presentation/scene/scene_setup.cpp
)
target_link_libraries(sketchstage_scene PUBLIC sketchstage_engine sketchstage_gltf sketchstage_systems PRIVATE nlohmann_json::nlohmann_json)

# The sessions (drawing, studio, presentation) without any GPU or window: what record, verify, hash and the fuzzers need.
add_library(sketchstage_session STATIC
  draw/drawing_session.cpp
  session_modes.cpp
  session_input.cpp
  file_kind.cpp
  recording.cpp
  studio/studio_session.cpp
  studio/studio_start.cpp
  session_recovery.cpp
  gesture_drawing.cpp
  presentation/presentation_session.cpp
  verify_corpus.cpp
  junit_report.cpp
)
target_link_libraries(sketchstage_session PUBLIC sketchstage_systems sketchstage_scene)

# The application: the subcommands and the command line.
add_library(sketchstage_game STATIC
  user_data.cpp
  live_loop.cpp
  window_saves.cpp
  session_view.cpp
  unfinished_sessions.cpp
  commands/verify_command.cpp
  commands/record_command.cpp
  commands/hash_command.cpp
  commands/script_command.cpp
  commands/replay_command.cpp
  draw/draw_command.cpp
  studio/studio_command.cpp
  studio/studio_window_command.cpp
  commands/gestures_command.cpp
  commands/gestures_draw_command.cpp
  presentation/present_command.cpp
  presentation/present_window_command.cpp
  window_playback.cpp
  track_playback.cpp
  commands/hid_command.cpp
  commands/hid_device_command.cpp
  presentation/scene_command.cpp
  presentation/site_command.cpp
)
target_link_libraries(sketchstage_game PUBLIC sketchstage_session sketchstage_scene sketchstage_render sketchstage_platform
                      sketchstage_hid_transport
                      PRIVATE nlohmann_json::nlohmann_json)

# The sources' git revision for --version, in a file of its own rewritten only when it changes.
set(revision_file ${CMAKE_CURRENT_BINARY_DIR}/source_revision.cpp)
add_custom_target(sketchstage_source_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DOUT=${revision_file} -P ${CMAKE_SOURCE_DIR}/tools/cmake/write_git_revision.cmake
  BYPRODUCTS ${revision_file} COMMENT "" VERBATIM)

add_executable(sketchstage main.cpp ${revision_file})
add_dependencies(sketchstage sketchstage_source_revision)
target_link_libraries(sketchstage PRIVATE sketchstage_game CLI11::CLI11)

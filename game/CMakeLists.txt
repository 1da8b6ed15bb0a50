# The presentation site: glTF scenes read into buildings, scenery, viewpoints and the sun.
add_library(sketchstage_scene STATIC
  scene/auto_framing.cpp
  scene/scene_notices.cpp
  scene/building_settings.cpp
  scene/extras_reader.cpp
  scene/site_settings.cpp
  scene/scene_materials.cpp
  scene/presentation_scene.cpp
  scene/scene_setup.cpp
)
target_link_libraries(sketchstage_scene PUBLIC sketchstage_engine sketchstage_gltf sketchstage_systems PRIVATE nlohmann_json::nlohmann_json)

# The sessions (drawing, studio, presentation) without any GPU or window: what record, verify, hash and the fuzzers need.
add_library(sketchstage_session STATIC
  session.cpp
  session_modes.cpp
  session_input.cpp
  file_kind.cpp
  recording.cpp
  studio_session.cpp
  studio_start.cpp
  session_recovery.cpp
  gesture_drawing.cpp
  presentation_session.cpp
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
  commands/draw_command.cpp
  commands/studio_command.cpp
  commands/studio_window_command.cpp
  commands/gestures_command.cpp
  commands/gestures_draw_command.cpp
  commands/present_command.cpp
  commands/present_window_command.cpp
  window_playback.cpp
  track_playback.cpp
  commands/hid_command.cpp
  commands/hid_device_command.cpp
  commands/scene_command.cpp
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

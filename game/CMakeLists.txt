# The application: session assembly, input loading, recording and the command line.
add_library(sketchstage_game STATIC
  session.cpp
  session_input.cpp
  recording.cpp
  user_data.cpp
  commands/verify_command.cpp
  commands/record_command.cpp
  commands/hash_command.cpp
  commands/replay_command.cpp
  commands/draw_command.cpp
)
target_link_libraries(sketchstage_game PUBLIC sketchstage_systems sketchstage_render sketchstage_platform)

add_executable(sketchstage main.cpp)
target_link_libraries(sketchstage PRIVATE sketchstage_game CLI11::CLI11)

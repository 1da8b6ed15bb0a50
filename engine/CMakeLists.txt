# The core: ECS, time, input, journal. No GL, no window: tests and replay verification link only this.
add_library(sketchstage_engine STATIC
  ecs/world.cpp
  input/event.cpp
  input/keys.cpp
  input/script.cpp
  journal/journal_writer.cpp
  journal/journal_reader.cpp
  journal/journal_codec.cpp
  core/atomic_file.cpp
  sim/verify.cpp
)
target_link_libraries(sketchstage_engine PUBLIC sketchstage_flags PRIVATE PkgConfig::XXHASH)

# Platform and GPU back ends (GLFW window, OSMesa headless context, GL loader, image I/O).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/platform/CMakeLists.txt)
  add_subdirectory(platform)
endif()

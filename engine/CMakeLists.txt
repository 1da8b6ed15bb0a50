# The core: ECS, time, input, journal. No GL, no window: tests and replay verification link only this.
add_library(sketchstage_engine STATIC
  ecs/world.cpp
  input/event.cpp
  input/keys.cpp
  input/script.cpp
  input/script_writer.cpp
  hid/recording.cpp
  hid/descriptor.cpp
  hid/pen_layout.cpp
  hid/pen_decoder.cpp
  hid/quirks.cpp
  hid/uclogic.cpp
  hid/tablet_area.cpp
  hid/pressure_curve.cpp
  hid/pen_events.cpp
  hid/capture_track.cpp
  journal/journal_writer.cpp
  journal/journal_reader.cpp
  journal/journal_codec.cpp
  core/atomic_file.cpp
  core/content_hash.cpp
  core/portable_math.cpp
  core/civil_time.cpp
  core/vertex_normals.cpp
  core/view_volume.cpp
  sim/verify.cpp
)
target_link_libraries(sketchstage_engine PUBLIC sketchstage_flags PRIVATE PkgConfig::XXHASH)

# GPU back end (GL loader, shaders, image files) and platform back ends (GLFW window, OSMesa).
add_subdirectory(gfx)
add_subdirectory(platform)
add_subdirectory(gltf)

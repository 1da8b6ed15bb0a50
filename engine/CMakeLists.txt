# The tablet device table is data (assets/tablets/devices.txt), built into the program so that
# reading a tablet needs no file beside it; the build is configured again when the table changes.
# As bytes, not a string literal: the table is longer than the 64 KiB a literal may portably be.
set(device_table_file ${CMAKE_SOURCE_DIR}/assets/tablets/devices.txt)
file(READ ${device_table_file} device_table_hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," SKETCHSTAGE_DEVICE_TABLE_BYTES "${device_table_hex}")
configure_file(hid/shipped_device_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/hid/shipped_device_table.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${device_table_file})

# The core: ECS, time, input, journal. No GL, no window: tests and replay verification link only this.
add_library(sketchstage_engine STATIC
  ecs/world.cpp
  input/event.cpp
  input/keys.cpp
  input/script.cpp
  input/script_writer.cpp
  input/session_length.cpp
  hid/recording.cpp
  hid/descriptor.cpp
  hid/pen_layout.cpp
  hid/pen_decoder.cpp
  hid/device_table.cpp
  hid/vendor_layout.cpp
  hid/udev_rules.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/hid/shipped_device_table.cpp
  hid/uclogic.cpp
  hid/tablet_area.cpp
  hid/pressure_curve.cpp
  hid/pen_events.cpp
  hid/capture_track.cpp
  journal/journal_writer.cpp
  journal/journal_reader.cpp
  journal/journal_codec.cpp
  core/atomic_file.cpp
  core/mapped_file.cpp
  core/content_hash.cpp
  core/portable_math.cpp
  core/civil_time.cpp
  core/vertex_normals.cpp
  core/view_volume.cpp
  core/quoted_text.cpp
  core/program_files.cpp
  core/json_position.cpp
  core/temporary_files.cpp
  sim/verify.cpp
)
target_link_libraries(sketchstage_engine PUBLIC sketchstage_flags PRIVATE PkgConfig::XXHASH)

# GPU back end (GL loader, shaders, image files) and platform back ends (GLFW window, OSMesa).
add_subdirectory(gfx)
add_subdirectory(platform)
add_subdirectory(gltf)

# An install puts modules in Debian's multiarch folder (lib/x86_64-linux-gnu/sketchstage) where
# the toolchain names one: tools/cmake/install.cmake.
if(CMAKE_LIBRARY_ARCHITECTURE)
  set_source_files_properties(core/program_files.cpp PROPERTIES
    COMPILE_DEFINITIONS SKETCHSTAGE_LIBRARY_ARCHITECTURE="${CMAKE_LIBRARY_ARCHITECTURE}")
endif()

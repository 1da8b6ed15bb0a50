# libFuzzer targets for every parser of outside data. Built by the clang-fuzz preset; run by
# tools/fuzz.sh (CI runs each for a bounded time).
foreach(target fuzz_script fuzz_journal fuzz_contour_document fuzz_gesture_set fuzz_labelled_strokes)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sketchstage_session)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The HID parsers need only the engine.
foreach(target fuzz_hid_descriptor fuzz_hid_recording fuzz_capture_track fuzz_device_table)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sketchstage_engine)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE sketchstage_scene)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)

# The JSON locator a save splices with, and the mesh adder (`site add`), need only the glTF library.
foreach(target fuzz_json_span fuzz_mesh_adder)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sketchstage_gltf)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# One target that builds them all: the clang-fuzz build preset builds it, so a new target is listed
# here only. tools/fuzz.sh runs every fuzz_* executable this directory builds.
add_custom_target(fuzz_targets)
add_dependencies(fuzz_targets fuzz_script fuzz_journal fuzz_contour_document fuzz_gesture_set
  fuzz_labelled_strokes fuzz_hid_descriptor fuzz_hid_recording fuzz_capture_track fuzz_device_table
  fuzz_scene fuzz_json_span fuzz_mesh_adder)

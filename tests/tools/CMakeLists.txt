sketchstage_test(demo_site_tests
  SOURCES demo_site/demo_site_test.cpp
  LIBS sketchstage_demo_site)

# The long-session check, short: memory flat after the warm-up and no slowdown per tick, in both
# sessions. The hour (`--minutes 60`) is run by hand; its figures are in docs/reliability.md.
foreach(session draw present)
  add_test(NAME soak_${session}_minutes COMMAND sketchstage_soak --minutes 4 --warmup 1 --session ${session})
  set_tests_properties(soak_${session}_minutes PROPERTIES LABELS soak)
endforeach()

# Every fuzz target replays its kept inputs (tools/fuzz/corpus: inputs that once failed, and seeds)
# and the shipped assets it reads, in every build, sanitized or not.
set(fuzz_dir ${CMAKE_SOURCE_DIR}/tools/fuzz)
set(fuzz_inputs_script ${fuzz_dir}/corpus/script ${CMAKE_SOURCE_DIR}/assets/scripts)
set(fuzz_inputs_journal ${fuzz_dir}/corpus/journal ${CMAKE_SOURCE_DIR}/tests/engine/journal/fixtures)
set(fuzz_inputs_contour_document ${fuzz_dir}/corpus/contour_document)
set(fuzz_inputs_gesture_set ${CMAKE_SOURCE_DIR}/assets/gestures)
set(fuzz_inputs_scene ${CMAKE_SOURCE_DIR}/assets/scenes/demo_site.gltf)
set(fuzz_inputs_device_table ${CMAKE_SOURCE_DIR}/assets/tablets)
foreach(kind script journal contour_document gesture_set scene device_table)
  add_executable(fuzz_${kind}_regression ${fuzz_dir}/fuzz_${kind}.cpp fuzz_replay_main.cpp)
  target_link_libraries(fuzz_${kind}_regression PRIVATE sketchstage_session sketchstage_scene)
  add_test(NAME fuzz_regression_${kind} COMMAND fuzz_${kind}_regression ${fuzz_inputs_${kind}})
  set_tests_properties(fuzz_regression_${kind} PROPERTIES LABELS fuzz)
endforeach()

add_test(NAME cli_render_by_egl COMMAND sketchstage render ${CMAKE_SOURCE_DIR}/assets/scenes/demo_site.gltf --gl egl --size 64x36
         --out ${CMAKE_BINARY_DIR}/egl_frame.png)
# Where EGL has no device the render says so and fails; where it has one (Mesa's software device
# counts), it draws.
set_tests_properties(cli_render_by_egl PROPERTIES PASS_REGULAR_EXPRESSION "rendered 64x36 .* by EGL device|headless OpenGL context \\\\(EGL\\\\)")

# The device table's importer on made-up checkouts of its sources (tools/import_tablets.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME import_tablets COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/import_tablets_test.py)
else()
  message(STATUS "python3 not found: the import_tablets test is left out")
endif()

# The install and the Debian package, in the release build only (what a user installs): each plays
# the walkthrough from a copy of the install or from the package installed into a throwaway root.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME install_plays_walkthrough COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
  find_program(DPKG_DEB dpkg-deb)
  if(DPKG_DEB)
    add_test(NAME deb_package_plays_walkthrough COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package_test.sh ${CMAKE_BINARY_DIR})
    set_tests_properties(deb_package_plays_walkthrough PROPERTIES RESOURCE_LOCK cpack TIMEOUT 300)
  endif()
endif()

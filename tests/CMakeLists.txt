find_package(GTest REQUIRED)
include(GoogleTest)

# sketchstage_test(NAME SOURCES... LIBS libs...): one test executable, its cases registered with ctest.
function(sketchstage_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} sketchstage_source_tree GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SKETCHSTAGE_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES ${ARG_PROPERTIES})
endfunction()

# sketchstage_window_test(TARGET LABELS...): a test that opens real windows. ctest runs it under
# its own Xvfb, so it never depends on (or disturbs) the user's display; one at a time, because
# parallel `xvfb-run -a` can race for the same display number. Without xvfb-run it runs as it is
# and its cases skip when GLFW finds no display. -noreset: an X server that resets when its last
# client leaves refuses the next test's connection while it does.
find_program(XVFB_RUN xvfb-run)
function(sketchstage_window_test target)
  target_link_libraries(${target} PRIVATE sketchstage_source_tree GTest::gtest GTest::gtest_main)
  if(XVFB_RUN)
    add_test(NAME ${target} COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24 -noreset" $<TARGET_FILE:${target}>)
  else()
    message(STATUS "xvfb-run not found: ${target} will skip unless a display is available")
    add_test(NAME ${target} COMMAND ${target})
  endif()
  # In the sanitizer build, LeakSanitizer is off here only: Mesa's GLX driver is unloaded when the
  # window closes, so what it keeps for the process cannot be traced to a library to suppress.
  # AddressSanitizer and UBSan stay on, in the programs these tests start too.
  set_tests_properties(${target} PROPERTIES TIMEOUT 120 RESOURCE_LOCK x_display LABELS "${ARGN}"
                       ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
endfunction()

add_subdirectory(components)
add_subdirectory(engine)
add_subdirectory(systems)
add_subdirectory(game)
add_subdirectory(tools)

# The house rules, checked on the source tree (tests/house_rules_test.cpp).
sketchstage_test(house_rules_tests SOURCES house_rules_test.cpp LIBS sketchstage_flags)

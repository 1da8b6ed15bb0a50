sketchstage_test(platform_tests
  SOURCES
    headless_context_test.cpp
    glfw_input_test.cpp
    glfw_no_display_test.cpp
    ../gfx/image_io_test.cpp
  LIBS sketchstage_platform glfw
  PROPERTIES LABELS platform)

# A real window needs an X server. ctest runs this one under its own Xvfb, so it never depends on
# (or disturbs) the user's display; without xvfb-run it runs as it is and skips when GLFW finds
# no display.
add_executable(window_tests glfw_window_test.cpp)
target_link_libraries(window_tests PRIVATE sketchstage_platform GTest::gtest GTest::gtest_main)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME window_tests
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:window_tests>)
else()
  message(STATUS "xvfb-run not found: window_tests will skip unless a display is available")
  add_test(NAME window_tests COMMAND window_tests)
endif()
set_tests_properties(window_tests PROPERTIES TIMEOUT 120 LABELS "platform;window")

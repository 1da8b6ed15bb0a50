sketchstage_test(platform_tests
  SOURCES
    headless_context_test.cpp
    glfw_input_test.cpp
    glfw_no_display_test.cpp
    ../gfx/image_io_test.cpp
    ../gfx/float_target_test.cpp
    ../gfx/software_renderer_test.cpp
  LIBS sketchstage_platform glfw
  PROPERTIES LABELS platform)

add_executable(window_tests glfw_window_test.cpp)
target_link_libraries(window_tests PRIVATE sketchstage_platform)
sketchstage_window_test(window_tests platform window)

# The HID transport on its own: `ctest -R Hid` runs it with the decoder's tests, no GL needed.
sketchstage_test(hid_transport_tests
  SOURCES
    hidraw_sysfs_test.cpp
    usb_strings_test.cpp
    hid_device_watch_test.cpp
    hid_reader_test.cpp
    live_tablets_test.cpp
    threaded_report_source_test.cpp
  LIBS sketchstage_hid_transport)

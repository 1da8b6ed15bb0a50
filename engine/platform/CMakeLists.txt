# Window (GLFW) and headless (OSMesa, or EGL on a device) contexts. GLFW loads libGL itself at run
# time; OSMesa and EGL (glvnd's dispatcher) are libraries of their own. The GL loader is filled from the context's get-proc-address, never by
# linking GL symbols, so the two can live in one process.
add_library(sketchstage_platform STATIC
  current_context.cpp
  headless_context.cpp
  headless_osmesa.cpp
  headless_egl.cpp
  glfw_input.cpp
  glfw_window.cpp
  x11_event_times.cpp
)
# Xlib for the server's event times (x11_event_times.cpp), which GLFW does not pass on.
target_link_libraries(sketchstage_platform
  PUBLIC sketchstage_gfx sketchstage_engine
  PRIVATE glfw PkgConfig::EGL X11::X11 ${CMAKE_DL_LIBS})
# OSMesa's header only: the library is opened with the first headless context (headless_osmesa.cpp).
target_include_directories(sketchstage_platform PRIVATE ${OSMESA_INCLUDE_DIRS})

# HID devices through hidapi's hidraw back end: enumeration, hot-plug rescans, non-blocking
# reads, and what sysfs adds (report descriptors). Parsing stays in engine/hid, which knows no hidapi.
add_library(sketchstage_hid_transport STATIC
  hidraw_sysfs.cpp
  usb_strings.cpp
  hid_device_watch.cpp
  hidapi_enumerator.cpp
  hid_reader.cpp
  live_tablets.cpp
  threaded_report_source.cpp
)
target_link_libraries(sketchstage_hid_transport PUBLIC sketchstage_engine Threads::Threads PRIVATE PkgConfig::HIDAPI)

# The HID tests in their own executable: `ctest -R Hid` runs them without building the rest.
sketchstage_test(hid_tests
  SOURCES
    recording_test.cpp
    udev_rules_test.cpp
    descriptor_test.cpp
    field_value_test.cpp
    pen_layout_test.cpp
    pen_decoder_test.cpp
    device_table_test.cpp
    vendor_layout_test.cpp
    uclogic_test.cpp
    tablet_area_test.cpp
    pressure_curve_test.cpp
    pen_events_test.cpp
    capture_track_test.cpp
  LIBS sketchstage_engine nlohmann_json::nlohmann_json)

# The HID tests in their own executable: `ctest -R Hid` runs them without building the rest.
sketchstage_test(hid_tests
  SOURCES
    recording_test.cpp
    descriptor_test.cpp
  LIBS sketchstage_engine)

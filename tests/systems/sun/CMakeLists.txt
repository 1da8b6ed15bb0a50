sketchstage_test(sun_tests
  SOURCES
    solar_position_test.cpp
    sun_clock_system_test.cpp
  LIBS sketchstage_systems)

sketchstage_test(sun_tests
  SOURCES
    civil_time_test.cpp
    solar_position_test.cpp
  LIBS sketchstage_systems)

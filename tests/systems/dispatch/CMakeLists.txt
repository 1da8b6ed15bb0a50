sketchstage_test(dispatch_tests
  SOURCES
    building_operators_test.cpp
    presentation_keys_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS dispatch)

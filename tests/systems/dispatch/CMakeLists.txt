sketchstage_test(dispatch_tests
  SOURCES
    building_operators_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS dispatch)

sketchstage_test(studio_tests
  SOURCES
    contour_document_test.cpp
    studio_view_system_test.cpp
    tool_system_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS studio)

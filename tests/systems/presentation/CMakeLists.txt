sketchstage_test(presentation_tests
  SOURCES
    screen_projection_test.cpp
    id_buffer_test.cpp
    occlusion_test.cpp
    style_keys_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS presentation)

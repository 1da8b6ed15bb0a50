sketchstage_test(component_tests
  SOURCES
    scene_mesh_test.cpp
  LIBS sketchstage_engine
  PROPERTIES LABELS components)

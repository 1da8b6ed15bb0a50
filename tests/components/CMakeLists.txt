sketchstage_test(component_tests
  SOURCES
    component_ids_test.cpp
    scene_mesh_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS components)

sketchstage_test(building_tests
  SOURCES
    building_frame_test.cpp
    skeleton_deformation_test.cpp
    deformation_easing_test.cpp
    building_shape_system_test.cpp
    polygon_triangulation_test.cpp
    raised_mesh_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS building)

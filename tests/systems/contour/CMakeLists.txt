sketchstage_test(contour_tests
  SOURCES
    scalis_edge_test.cpp
    skeleton_field_test.cpp
    marching_lattice_test.cpp
    marching_squares_test.cpp
    axis_box_test.cpp
    contour_extraction_test.cpp
    dirty_region_test.cpp
    region_topology_test.cpp
    contour_tracking_test.cpp
    curvature_word_test.cpp
    contour_system_test.cpp
    contour_reading_system_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS contour)

sketchstage_test(camera_tests
  SOURCES
    quaternion_slerp_test.cpp
    camera_system_test.cpp
    free_orbit_test.cpp
    walkthrough_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS camera)

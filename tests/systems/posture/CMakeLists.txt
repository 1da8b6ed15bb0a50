sketchstage_test(posture_tests
  SOURCES
    characteristic_branch_test.cpp
    beam_chain_test.cpp
    rigid_details_test.cpp
    ghost_tracking_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS posture)

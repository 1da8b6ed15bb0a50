sketchstage_test(structuring_tests
  SOURCES
    structuring_test.cpp
    egg_guide_test.cpp
    branch_joining_test.cpp
    stroke_operator_test.cpp
    carving_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS structuring)

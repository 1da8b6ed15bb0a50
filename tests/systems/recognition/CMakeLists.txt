sketchstage_test(recognition_tests
  SOURCES
    point_filter_test.cpp
    rubine_features_test.cpp
    stroke_timing_test.cpp
    symmetric_matrix_test.cpp
    rubine_classifier_test.cpp
    stroke_template_test.cpp
    direction_warping_test.cpp
    template_recognizer_test.cpp
    protractor_test.cpp
    gesture_recognizer_test.cpp
    labelled_strokes_test.cpp
    gesture_set_test.cpp
    gesture_eval_test.cpp
    gesture_classifier_test.cpp
    gesture_hint_test.cpp
    gesture_recognition_system_test.cpp
    presentation_gesture_set_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS recognition)

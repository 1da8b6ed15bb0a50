sketchstage_test(scene_tests
  SOURCES
    auto_framing_test.cpp
    building_settings_test.cpp
    drawn_extras_test.cpp
    presentation_scene_test.cpp
    scene_notices_test.cpp
    scene_setup_test.cpp
  LIBS sketchstage_scene nlohmann_json::nlohmann_json)

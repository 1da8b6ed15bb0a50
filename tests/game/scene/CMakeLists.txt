sketchstage_test(scene_tests
  SOURCES
    building_settings_test.cpp
    presentation_scene_test.cpp
    scene_setup_test.cpp
  LIBS sketchstage_scene nlohmann_json::nlohmann_json)

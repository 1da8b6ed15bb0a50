sketchstage_test(gltf_tests
  SOURCES
    glb_container_test.cpp
    confined_files_test.cpp
    json_shape_test.cpp
    gltf_loader_test.cpp
    material_reader_test.cpp
    extras_writer_test.cpp
  LIBS sketchstage_gltf nlohmann_json::nlohmann_json)

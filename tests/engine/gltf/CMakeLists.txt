sketchstage_test(gltf_tests
  SOURCES
    glb_container_test.cpp
    confined_files_test.cpp
    data_uri_test.cpp
    json_span_test.cpp
    model_reader_test.cpp
    mesh_instancing_test.cpp
    data_use_test.cpp
    buffer_loader_test.cpp
    unread_checks_test.cpp
    rig_checks_test.cpp
    data_checks_test.cpp
    json_shape_test.cpp
    gltf_loader_test.cpp
    material_reader_test.cpp
    extras_writer_test.cpp
  LIBS sketchstage_gltf nlohmann_json::nlohmann_json)

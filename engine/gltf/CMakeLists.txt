# glTF 2.0 scene I/O: the file's JSON read into tinygltf's model types (header-only; compiled once
# in tinygltf_implementation.cpp) by our own reader, which checks and places every fault.
add_library(sketchstage_gltf STATIC
  tinygltf_implementation.cpp
  glb_container.cpp
  confined_files.cpp
  data_uri.cpp
  model_reader.cpp
  data_use.cpp
  buffer_loader.cpp
  unread_checks.cpp
  rig_checks.cpp
  data_checks.cpp
  accessor_reader.cpp
  node_graph.cpp
  json_span.cpp
  json_shape.cpp
  file_checks.cpp
  material_reader.cpp
  mesh_instancing.cpp
  image_reader.cpp
  scene_reader.cpp
  gltf_loader.cpp
  extras_writer.cpp
  mesh_adder.cpp
  scene_files.cpp
)
target_include_directories(sketchstage_gltf SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
# Identical in every file that includes tiny_gltf.h (tests too), so its classes agree between them.
target_compile_definitions(sketchstage_gltf PUBLIC
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE TINYGLTF_NO_FS)
target_link_libraries(sketchstage_gltf PUBLIC sketchstage_engine nlohmann_json::nlohmann_json)

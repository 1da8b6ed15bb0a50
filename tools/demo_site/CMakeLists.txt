# The demo site generator (seed 001's scene). Run: make_demo_site assets/scenes/demo_site.gltf
add_library(sketchstage_demo_site STATIC palette_png.cpp site_textures.cpp site_mesh.cpp demo_site.cpp)
target_link_libraries(sketchstage_demo_site PUBLIC sketchstage_scene PRIVATE nlohmann_json::nlohmann_json)
add_executable(make_demo_site make_demo_site.cpp)
target_link_libraries(make_demo_site PRIVATE sketchstage_demo_site)

#include "engine/gltf/mesh_adder.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/gltf_loader.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A box's worth of a mesh: one triangle up, enough to find again.
AddedMesh triangle() {
  AddedMesh m;
  m.name = "new tower";
  m.positions = {{0, 0, 0}, {4, 0, 0}, {0, 9, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices = {0, 1, 2};
  m.translation = {10.0, 0.0, -5.0};
  m.extras_json = R"({"sketchstage":{"role":"building","importance":7}})";
  return m;
}

const Node* named(const Scene& scene, const std::string& name) {
  for (const Node& n : scene.nodes)
    if (n.name == name) return &n;
  return nullptr;
}

class MeshAdderTest : public test::SceneFolderTest {};

TEST_F(MeshAdderTest, TheNodeIsAddedToTheSceneWithItsMeshAndExtras) {
  json doc = test::quad_gltf();
  const std::string text = doc.dump(4) + "\n";
  test::write_text(dir_ / "site.gltf", text);
  EXPECT_EQ(add_mesh_node(dir_ / "site.gltf", dir_ / "out.gltf", triangle()), 2u);
  const Scene scene = load_gltf(dir_ / "out.gltf");
  ASSERT_EQ(scene.nodes.size(), 3u);
  const Node* tower = named(scene, "new tower");
  ASSERT_NE(tower, nullptr);
  ASSERT_NE(tower->mesh, nullptr);
  EXPECT_EQ(tower->mesh->positions, triangle().positions);
  EXPECT_EQ(tower->mesh->indices, triangle().indices);
  EXPECT_EQ(glm::dvec3(tower->world[3]), glm::dvec3(10.0, 0.0, -5.0));
  EXPECT_EQ(json::parse(tower->extras_json)["sketchstage"]["importance"], 7);
  ASSERT_EQ(tower->mesh->parts.size(), 1u);
  ASSERT_EQ(scene.materials.size(), 1u) << "a material of its own";
  EXPECT_EQ(tower->mesh->parts[0].material, 0);
  // The rest of the file as it was: the first node's text, in the file's own indentation, is still there.
  const std::vector<std::uint8_t> saved = read_whole_file(dir_ / "out.gltf");
  const std::string out(saved.begin(), saved.end());
  const std::string asset = json{{"asset", doc["asset"]}}.dump(4);
  EXPECT_NE(out.find(asset.substr(2, asset.size() - 4)), std::string::npos) << out;
  EXPECT_EQ(read_whole_file(dir_ / "site.gltf"), std::vector<std::uint8_t>(text.begin(), text.end())) << "the site is untouched";
}

TEST_F(MeshAdderTest, AGlbKeepsItsBinaryChunkByteForByte) {
  const std::vector<std::uint8_t> bin = {1, 2, 3, 4, 5, 6, 7, 8};
  write_file_atomically(dir_ / "s.glb",
                        join_glb(R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"name":"a"}],"buffers":[{"byteLength":8}]})",
                                 std::vector<std::uint8_t>{8, 0, 0, 0, 'B', 'I', 'N', 0, 1, 2, 3, 4, 5, 6, 7, 8}));
  add_mesh_node(dir_ / "s.glb", dir_ / "s.glb", triangle());
  const std::vector<std::uint8_t> bytes = read_whole_file(dir_ / "s.glb");
  const GlbParts parts = split_glb(bytes, "s.glb");
  EXPECT_EQ(std::vector<std::uint8_t>(parts.bin.begin(), parts.bin.end()), bin);
  const json root = json::parse(std::string(parts.json));
  EXPECT_EQ(root["scenes"][0]["nodes"], json::array({0, 1}));
  EXPECT_EQ(root["buffers"].size(), 2u);
  EXPECT_EQ(root["buffers"][1]["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0), 0u);
}

TEST_F(MeshAdderTest, WhatCannotBeAddedIsRefusedBeforeAnythingIsWritten) {
  test::write_text(dir_ / "site.gltf", test::quad_gltf().dump());
  AddedMesh broken = triangle();
  broken.indices = {0, 1, 7};
  EXPECT_THROW(add_mesh_node(dir_ / "site.gltf", dir_ / "out.gltf", broken), GltfError);
  EXPECT_THROW(add_mesh_node(dir_ / "site.gltf", dir_ / "out.glb", triangle()), GltfError) << "another container";
  json no_scene = test::quad_gltf();
  no_scene.erase("scenes");
  no_scene.erase("scene");
  test::write_text(dir_ / "bare.gltf", no_scene.dump());
  try {
    add_mesh_node(dir_ / "bare.gltf", dir_ / "out.gltf", triangle());
    FAIL() << "a file without scenes has nowhere to put the building";
  } catch (const GltfError& e) {
    EXPECT_NE(std::string(e.what()).find("/scenes: there is no scene to add the building to"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "out.gltf"));
  EXPECT_FALSE(fs::exists(dir_ / "out.glb"));
}

}  // namespace
}  // namespace sks::gltf

#include "engine/gltf/mesh_instancing.hpp"

#include <gtest/gtest.h>

#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/gltf_loader.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

using nlohmann::json;

json instanced_quad() { return test::instanced_quad_gltf({0, 0, 0, 5, 0, 0, 0, 0, 7}); }

Scene load(const json& doc) {
  const std::string text = doc.dump();
  return load_gltf_bytes(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), "s.gltf");
}

TEST(MeshInstancing, DrawsTheMeshAtEachInstanceInsideTheNode) {
  const Scene scene = load(instanced_quad());
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
  std::vector<glm::vec3> firsts;
  for (const Node& node : scene.nodes)
    if (node.mesh) {
      EXPECT_EQ(node.index, 0u);
      EXPECT_EQ(node.mesh, scene.nodes[0].mesh) << "one mesh read for every instance";
      firsts.emplace_back(node.world * glm::dvec4(glm::dvec3(node.mesh->positions[0]), 1.0));
    }
  // The node's own translation (10, 0, 0), then each instance's.
  EXPECT_EQ(firsts, (std::vector<glm::vec3>{{10, 0, 0}, {15, 0, 0}, {10, 0, 7}}));
  EXPECT_EQ(scene.nodes[0].instance, 1u);
  EXPECT_EQ(scene.nodes[2].instance, 3u);
}

TEST(MeshInstancing, NamesTheFaultOfAnAttribute) {
  json doc = instanced_quad();
  doc["accessors"][2]["type"] = "VEC4";
  doc["accessors"][2]["count"] = 2;
  try {
    load(doc);
    ADD_FAILURE() << "loaded";
  } catch (const GltfError& e) {
    EXPECT_STREQ(e.what(), "s.gltf: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/TRANSLATION: must be VEC3");
  }
  doc = instanced_quad();
  doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = json::object();
  try {
    load(doc);
    ADD_FAILURE() << "loaded";
  } catch (const GltfError& e) {
    EXPECT_STREQ(e.what(), "s.gltf: /nodes/0/extensions/EXT_mesh_gpu_instancing/attributes: needs TRANSLATION, ROTATION or SCALE");
  }
}

}  // namespace
}  // namespace sks::gltf

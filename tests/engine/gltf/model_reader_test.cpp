#include "engine/gltf/model_reader.hpp"

#include <gtest/gtest.h>

#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {
namespace {

using nlohmann::json;

TEST(ModelReader, KeepsWhatTinygltf27WouldRefuseOrDrop) {
  const json doc = {{"asset", {{"version", "2.0"}}},
                    {"accessors", {{{"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},  // no bufferView: zeros
                                   {{"componentType", 5126}, {"count", 1}, {"type", "NotaVEC3"}}}},
                    {"buffers", {{{"byteLength", 4}}}},  // a .gltf buffer without a uri
                    {"nodes", {{{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}, {"translation", {1, 2, 3}}}}}};
  const tinygltf::Model model = read_model(doc, "s.gltf");
  ASSERT_EQ(model.accessors.size(), 2u);
  EXPECT_EQ(model.accessors[0].bufferView, -1);
  EXPECT_EQ(model.accessors[0].type, TINYGLTF_TYPE_VEC3);
  EXPECT_EQ(model.accessors[1].type, -1) << "an unknown type is left for whatever reads it to refuse";
  ASSERT_EQ(model.buffers.size(), 1u);
  EXPECT_TRUE(model.buffers[0].data.empty());
  ASSERT_EQ(model.nodes.size(), 1u);
  EXPECT_EQ(model.nodes[0].matrix.size(), 16u);
  EXPECT_EQ(model.nodes[0].translation, (std::vector<double>{1, 2, 3})) << "kept, for the matrix-and-TRS check to see";
}

TEST(ModelReader, ReadsDefaultsAsGltfGivesThem) {
  const json doc = {{"asset", {{"version", "2.0"}}},
                    {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
                    {"samplers", {json::object()}},
                    {"textures", {json::object()}}};
  const tinygltf::Model model = read_model(doc, "s.gltf");
  EXPECT_EQ(model.defaultScene, -1);
  EXPECT_EQ(model.meshes[0].primitives[0].mode, TINYGLTF_MODE_TRIANGLES);
  EXPECT_EQ(model.meshes[0].primitives[0].indices, -1);
  EXPECT_EQ(model.samplers[0].wrapS, TINYGLTF_TEXTURE_WRAP_REPEAT);
  EXPECT_EQ(model.textures[0].source, -1);
}

TEST(ModelReader, RefusesIndicesBeyondAnInt) {
  const json doc = {{"asset", {{"version", "2.0"}}}, {"nodes", {{{"mesh", 4294967296.0}}}}};
  try {
    read_model(doc, "s.gltf");
    ADD_FAILURE() << "read";
  } catch (const GltfError& e) {
    EXPECT_STREQ(e.what(), "s.gltf: /nodes/0/mesh: too large a number");
  }
}

}  // namespace
}  // namespace sks::gltf

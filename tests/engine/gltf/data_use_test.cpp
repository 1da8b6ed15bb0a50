#include "engine/gltf/data_use.hpp"

#include <gtest/gtest.h>

#include "engine/gltf/model_reader.hpp"

namespace sks::gltf {
namespace {

using nlohmann::json;

// Accessors: 0 POSITION, 1 NORMAL, 2 indices, 3 an animation's key times, 4 nothing's; views 0..4 one each.
json document() {
  json doc = {{"asset", {{"version", "2.0"}}},
              {"meshes", {{{"name", "Circle.003"}, {"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}}}}}},
              {"animations", {{{"samplers", {{{"input", 3}, {"output", 3}}}}}}},
              {"buffers", {{{"byteLength", 100}}, {{"byteLength", 4}}}},
              {"images", {{{"bufferView", 4}, {"mimeType", "image/png"}}}}};
  for (int i = 0; i < 5; ++i) {
    doc["accessors"].push_back({{"bufferView", i}, {"componentType", 5126}, {"count", 1}, {"type", "SCALAR"}});
    doc["bufferViews"].push_back({{"buffer", i == 4 ? 1 : 0}, {"byteLength", 4}});
  }
  return doc;
}

TEST(DataUse, NamesWhereEachAccessorIsRead) {
  const json doc = document();
  const DataUse use = find_data_use(read_model(doc, "s.gltf"), doc);
  EXPECT_EQ(use.accessor_reader[0], "/meshes/0 \"Circle.003\"/primitives/0/attributes/POSITION");
  EXPECT_EQ(use.accessor_reader[1], "") << "normals are worked out again";
  EXPECT_EQ(use.accessor_user[1], "/meshes/0 \"Circle.003\"/primitives/0/attributes/NORMAL");
  EXPECT_EQ(use.accessor_reader[2], "/meshes/0 \"Circle.003\"/primitives/0/indices");
  EXPECT_EQ(use.accessor_reader[3], "");
  EXPECT_EQ(use.accessor_user[3], "/animations/0/samplers/0/input");
  EXPECT_EQ(use.accessor_user[4], "");
}

TEST(DataUse, FollowsReadAccessorsToTheirViewsAndBuffers) {
  const json doc = document();
  const DataUse use = find_data_use(read_model(doc, "s.gltf"), doc);
  EXPECT_NE(use.view_reader[0], "");
  EXPECT_EQ(use.view_reader[1], "");
  EXPECT_NE(use.view_reader[2], "");
  EXPECT_EQ(use.view_reader[3], "");
  EXPECT_TRUE(use.view_for_image[4]);
  EXPECT_EQ(use.buffer_reader[0], use.view_reader[0]);
  EXPECT_EQ(use.buffer_reader[1], "");
  EXPECT_TRUE(use.buffer_for_image[1]);
}

TEST(DataUse, PointsAndLinesAreNotRead) {
  json doc = document();
  doc["meshes"][0]["primitives"][0]["mode"] = 1;
  const DataUse use = find_data_use(read_model(doc, "s.gltf"), doc);
  EXPECT_EQ(use.accessor_reader[0], "");
  EXPECT_EQ(use.accessor_reader[2], "");
}

}  // namespace
}  // namespace sks::gltf

#include "engine/gltf/json_shape.hpp"

#include <span>

#include <gtest/gtest.h>

#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/gltf_loader.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

using nlohmann::json;

std::string error_of(const json& doc) {
  try {
    check_json_shape(doc, "s.gltf");
  } catch (const GltfError& e) {
    return e.what();
  }
  return "";
}

TEST(GltfJsonShape, TheQuadAndIntegersWrittenAsFloatsPass) {
  EXPECT_EQ(error_of(test::quad_gltf()), "");
  json doc = test::quad_gltf();
  doc["accessors"][0]["count"] = 4.0;
  doc["nodes"][0]["mesh"] = 0.0;
  EXPECT_EQ(error_of(doc), "");
}

TEST(GltfJsonShape, AMemberOfTheWrongTypeIsNamedByItsPointer) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["mesh"] = "0";
  EXPECT_EQ(error_of(doc), "s.gltf: /nodes/0/mesh: expected an index (a whole number, 0 or more)");
  doc = test::quad_gltf();
  doc["nodes"][0]["children"] = {1.5};
  EXPECT_EQ(error_of(doc), "s.gltf: /nodes/0/children/0: expected an index (a whole number, 0 or more)");
  doc = test::quad_gltf();
  doc["nodes"][0]["translation"] = "up";
  EXPECT_EQ(error_of(doc), "s.gltf: /nodes/0/translation: expected an array of numbers");
  doc = test::quad_gltf();
  doc["accessors"][1]["count"] = -6;
  EXPECT_EQ(error_of(doc), "s.gltf: /accessors/1/count: expected a whole number, 0 or more");
  doc = test::quad_gltf();
  doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = "0";
  EXPECT_EQ(error_of(doc), "s.gltf: /meshes/0/primitives/0/attributes/POSITION: expected an accessor index (a whole number, 0 or more)");
  doc = test::quad_gltf();
  doc["meshes"][0]["primitives"][0]["attributes"]["A/B~C"] = -1;
  EXPECT_EQ(error_of(doc), "s.gltf: /meshes/0/primitives/0/attributes/A~1B~0C: expected an accessor index (a whole number, 0 or more)");
  doc = test::quad_gltf();
  doc["cameras"][0]["perspective"]["yfov"] = "wide";
  EXPECT_EQ(error_of(doc), "s.gltf: /cameras/0/perspective/yfov: expected a number");
  doc = test::quad_gltf();
  doc["scene"] = "0";
  EXPECT_EQ(error_of(doc), "s.gltf: /scene: expected an index (a whole number, 0 or more)");
  doc = test::quad_gltf();
  doc["nodes"] = json::object();
  EXPECT_EQ(error_of(doc), "s.gltf: /nodes: expected an array of objects");
}

TEST(GltfJsonShape, ARequiredMemberMissingIsNamedByItsPointer) {
  json doc = test::quad_gltf();
  doc["accessors"][0].erase("count");
  EXPECT_EQ(error_of(doc), "s.gltf: /accessors/0/count: missing");
  doc = test::quad_gltf();
  doc["bufferViews"][1].erase("buffer");
  EXPECT_EQ(error_of(doc), "s.gltf: /bufferViews/1/buffer: missing");
  doc = test::quad_gltf();
  doc["meshes"][0]["primitives"][0].erase("attributes");
  EXPECT_EQ(error_of(doc), "s.gltf: /meshes/0/primitives/0/attributes: missing");
  doc = test::quad_gltf();
  doc["cameras"][0]["perspective"].erase("znear");
  EXPECT_EQ(error_of(doc), "s.gltf: /cameras/0/perspective/znear: missing");
}

// What tinygltf 2.7 would have dropped without a word (the building vanishes) is refused on load.
TEST(GltfJsonShape, TheLoaderRefusesWhatTinygltfWouldDrop) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["mesh"] = "0";
  const std::string text = doc.dump();
  try {
    load_gltf_bytes(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), "mem.gltf");
    FAIL() << "loaded";
  } catch (const GltfError& e) {
    EXPECT_STREQ(e.what(), "mem.gltf: /nodes/0/mesh: expected an index (a whole number, 0 or more)");
  }
}

}  // namespace
}  // namespace sks::gltf

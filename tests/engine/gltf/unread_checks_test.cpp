#include "engine/gltf/unread_checks.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "engine/gltf/model_reader.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

using nlohmann::json;

std::vector<std::string> warnings_of(const json& doc) {
  std::vector<std::string> warnings;
  warn_of_unread_faults(doc, read_model(doc, "s.gltf"), "s.gltf", warnings);
  return warnings;
}

bool warns(const json& doc, const std::string& expected) {
  const std::vector<std::string> w = warnings_of(doc);
  const bool found = std::find(w.begin(), w.end(), expected) != w.end();
  if (!found)
    for (const std::string& line : w) std::cerr << "  had: " << line << "\n";
  return found;
}

TEST(UnreadChecks, AValidSampleHasNone) { EXPECT_TRUE(warnings_of(test::quad_gltf()).empty()); }

TEST(UnreadChecks, EmptyArraysAndUndeclaredExtensions) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["children"] = json::array();
  doc["nodes"][0]["extensions"] = {{"EXT_something", 3}};
  EXPECT_TRUE(warns(doc, "s.gltf: /nodes/0/children: an empty array (glTF leaves out what would be empty)"));
  EXPECT_TRUE(warns(doc, "s.gltf: /nodes/0/extensions/EXT_something: an extension's value must be an object"));
  EXPECT_TRUE(warns(doc, "s.gltf: /nodes/0/extensions/EXT_something: the extension EXT_something is not declared in extensionsUsed"));
  doc["nodes"][0]["extras"] = {{"tags", json::array()}};
  doc["nodes"][0].erase("children");
  doc["nodes"][0].erase("extensions");
  EXPECT_TRUE(warnings_of(doc).empty()) << "extras are the author's own";
}

TEST(UnreadChecks, AttributeNamesAndSets) {
  json doc = test::quad_gltf();
  doc["meshes"][0]["primitives"][0]["attributes"]["UNKNOWN"] = 0;
  doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = 0;
  EXPECT_TRUE(warns(doc, "s.gltf: /meshes/0/primitives/0/attributes/UNKNOWN: 'UNKNOWN' is not a glTF attribute name (custom ones start with '_')"));
  EXPECT_TRUE(warns(doc, "s.gltf: /meshes/0/primitives/0/attributes: numbered sets (TEXCOORD_n, COLOR_n, ...) must run from 0 without gaps"));
}

TEST(UnreadChecks, TexturesNothingDrawsStillReferToWhatExists) {
  json doc = test::quad_gltf();
  doc["textures"] = {{{"source", 4}}};
  doc["materials"] = {{{"occlusionTexture", {{"index", 2}}}}};
  EXPECT_TRUE(warns(doc, "s.gltf: /textures/0/source: refers to images 4, which does not exist"));
  EXPECT_TRUE(warns(doc, "s.gltf: /materials/0/occlusionTexture/index: refers to textures 2, which does not exist"));
}

TEST(UnreadChecks, LayoutOfDataNoMeshReads) {
  json doc = test::quad_gltf();
  doc["accessors"].push_back({{"byteOffset", 0}, {"componentType", 5126}, {"count", 1}, {"type", "SCALAR"}});
  doc["accessors"].push_back({{"bufferView", 1}, {"byteOffset", 2}, {"componentType", 5126}, {"count", 1}, {"type", "SCALAR"}});
  EXPECT_TRUE(warns(doc, "s.gltf: /accessors/2/byteOffset: given without a bufferView"));
  EXPECT_TRUE(warns(doc, "s.gltf: /accessors/3/byteOffset: not a multiple of the component size, 4"));
}

}  // namespace
}  // namespace sks::gltf

#include "engine/gltf/data_checks.hpp"

#include <algorithm>
#include <cstring>

#include <gtest/gtest.h>

#include "engine/gltf/data_uri.hpp"
#include "engine/gltf/model_reader.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

using nlohmann::json;

// quad_gltf with `values` (floats) in buffer 1 and accessor 2 over them, of `type`.
struct Sample {
  json doc = test::quad_gltf();
  tinygltf::Model model;

  Sample(const std::vector<float>& values, const char* type) {
    doc["buffers"].push_back({{"byteLength", values.size() * 4}});
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteLength", values.size() * 4}});
    const std::size_t components = std::string(type) == "SCALAR" ? 1 : std::string(type) == "VEC3" ? 3 : std::string(type) == "VEC4" ? 4 : 16;
    doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", values.size() / components}, {"type", type}});
    bytes.resize(values.size() * 4);
    std::memcpy(bytes.data(), values.data(), bytes.size());
  }
  std::vector<std::string> warnings() {
    model = read_model(doc, "s.gltf");
    std::string why;
    model.buffers[0].data = decode_data_uri(doc["buffers"][0]["uri"], why)->bytes;
    model.buffers[1].data = bytes;
    std::vector<std::string> out;
    warn_of_data_faults(doc, model, "s.gltf", out);
    return out;
  }
  std::vector<unsigned char> bytes;
};

TEST(DataChecks, BoundsThatDoNotMatchTheData) {
  Sample s({1, 2, 3, 4, 5, 6}, "VEC3");
  s.doc["accessors"][2]["min"] = {1, 2, 0};
  s.doc["accessors"][2]["max"] = {4, 5, 6};
  const auto w = s.warnings();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "s.gltf: /accessors/2/min/2: declares 0.000000, the data's least is 3.000000");
}

TEST(DataChecks, NormalsColoursAndWeights) {
  Sample s({0, 0, 2, 0, 1, 0}, "VEC3");
  s.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
  auto w = s.warnings();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "s.gltf: /meshes/0/primitives/0/attributes/NORMAL: vector 0 is not of unit length");

  Sample c({0.5f, 0.5f, 1.5f, 0, 0, 0}, "VEC3");
  c.doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 2;
  EXPECT_EQ(c.warnings().at(0), "s.gltf: /meshes/0/primitives/0/attributes/COLOR_0: colour 0 lies outside 0 to 1");

  Sample k({0.5f, 0.25f, 0, 0, 1, 0, 0, 0}, "VEC4");
  k.doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = 2;
  EXPECT_EQ(k.warnings().at(0), "s.gltf: /meshes/0/primitives/0/attributes/WEIGHTS_0: the weights of vertex 0 sum to 0.750000, not 1");
}

TEST(DataChecks, KeyTimesGoForwardAndRotationsAreUnit) {
  Sample s({0, 1, 1}, "SCALAR");
  s.doc["animations"] = {{{"samplers", {{{"input", 2}, {"output", 2}}}}}};
  EXPECT_EQ(s.warnings().at(0), "s.gltf: /animations/0/samplers/0/input: key time 2 is negative or not after the one before");

  Sample r({0, 0, 0, 1, 0, 0, 0, 2}, "VEC4");
  r.doc["animations"] = {{{"samplers", {{{"input", 1}, {"output", 2}}}}, {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}}};
  const auto w = r.warnings();
  EXPECT_NE(std::find(w.begin(), w.end(), "s.gltf: /animations/0/channels/0/sampler: rotation 1 is not a unit quaternion"), w.end());
}

TEST(DataChecks, InverseBindMatricesAreAffine) {
  std::vector<float> m = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  m[3] = 0.5f;
  Sample s(m, "MAT4");
  s.doc["accessors"][2]["type"] = "MAT4";
  s.doc["skins"] = {{{"joints", {0}}, {"inverseBindMatrices", 2}}};
  EXPECT_EQ(s.warnings().at(0), "s.gltf: /skins/0/inverseBindMatrices: matrix 0 is not affine (its last row is not 0 0 0 1)");
}

}  // namespace
}  // namespace sks::gltf

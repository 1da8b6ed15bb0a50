#include "engine/gltf/rig_checks.hpp"

#include <algorithm>
#include <iostream>

#include <gtest/gtest.h>

#include "tests/support/gltf_samples.hpp"

namespace sks::gltf {
namespace {

using nlohmann::json;

bool warns(const json& doc, const std::string& expected) {
  std::vector<std::string> w;
  warn_of_rig_faults(doc, Warner("s.gltf", w));
  const bool found = std::find(w.begin(), w.end(), expected) != w.end();
  if (!found)
    for (const std::string& line : w) std::cerr << "  had: " << line << "\n";
  return found;
}

TEST(RigChecks, AValidSampleHasNone) {
  std::vector<std::string> w;
  warn_of_rig_faults(test::quad_gltf(), Warner("s.gltf", w));
  EXPECT_TRUE(w.empty());
}

TEST(RigChecks, AnimationsAndSkinsReferToWhatExists) {
  json doc = test::quad_gltf();
  doc["animations"] = {{{"channels", {{{"sampler", 2}, {"target", {{"node", 9}, {"path", "rotation"}}}}}}, {"samplers", {{{"input", 7}}}}}};
  doc["skins"] = {{{"joints", {0, 5}}}};
  EXPECT_TRUE(warns(doc, "s.gltf: /animations/0/channels/0/sampler: refers to sampler 2, which does not exist"));
  EXPECT_TRUE(warns(doc, "s.gltf: /animations/0/channels/0/target/node: refers to nodes 9, which does not exist"));
  EXPECT_TRUE(warns(doc, "s.gltf: /animations/0/samplers/0: has no output, which glTF requires"));
  EXPECT_TRUE(warns(doc, "s.gltf: /animations/0/samplers/0/input: refers to accessors 7, which does not exist"));
  EXPECT_TRUE(warns(doc, "s.gltf: /skins/0/joints/1: refers to node 5, which does not exist"));
}

TEST(RigChecks, NodesThatShearOrMorphWithoutTargets) {
  json doc = test::quad_gltf();
  doc["nodes"][0].erase("translation");
  doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  doc["nodes"][1]["weights"] = {0.5};
  EXPECT_TRUE(warns(doc, "s.gltf: /nodes/0/matrix: is not a translation, rotation and scale (it shears or projects); drawn as it is"));
  EXPECT_TRUE(warns(doc, "s.gltf: /nodes/1/weights: weights without a mesh to morph"));
}

TEST(RigChecks, ASkinsJointsShareARootAndItsSkeletonIsIt) {
  json doc = test::quad_gltf();
  doc["nodes"].push_back({{"name", "hip"}});
  doc["skins"] = {{{"joints", {0, 2}}, {"skeleton", 1}}};
  EXPECT_TRUE(warns(doc, "s.gltf: /skins/0/joints: the joints have no common root"));
  EXPECT_TRUE(warns(doc, "s.gltf: /skins/0/skeleton: is not the root of every joint"));
}

}  // namespace
}  // namespace sks::gltf

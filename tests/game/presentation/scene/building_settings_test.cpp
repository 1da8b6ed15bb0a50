#include "game/presentation/scene/building_settings.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/gltf/gltf_error.hpp"

namespace sks::game {
namespace {

std::string error_of(const std::string& extras) {
  try {
    read_building_settings(extras, "/nodes/3", "s.gltf");
  } catch (const gltf::GltfError& e) {
    return e.what();
  }
  return "";
}

TEST(BuildingSettings, ReadsTheSchema) {
  const BuildingSettings s = read_building_settings(
      R"({"sketchstage": {"importance": 8, "deformation": {"stretch": 1.5, "bend_angle_deg": 20, "bend_direction_deg": 90,
          "twist_deg": -30, "bumps": [{"height": 0.7, "extent": 0.2, "amount": 0.3}]}}})",
      "/nodes/3", "s.gltf");
  EXPECT_TRUE(s.present);
  EXPECT_EQ(s.importance, 8);
  EXPECT_EQ(s.deformation.stretch, 1.5);
  EXPECT_EQ(s.deformation.bend_direction_deg, 90);
  EXPECT_EQ(s.deformation.twist_deg, -30);
  ASSERT_EQ(s.deformation.bumps.size(), 1u);
  EXPECT_EQ(s.deformation.bumps[0].amount, 0.3);
}

TEST(BuildingSettings, DefaultsWhenAbsent) {
  for (const char* extras : {"", "5", R"({"other": 1})", R"({"sketchstage": {}})"}) {
    const BuildingSettings s = read_building_settings(extras, "/nodes/0", "s.gltf");
    EXPECT_EQ(s.importance, 5);
    EXPECT_EQ(s.deformation, BuildingDeformation{});
  }
  EXPECT_EQ(read_building_settings(R"({"sketchstage": {"role": "scenery"}})", "/nodes/0", "s.gltf").role, NodeRole::scenery);
}

TEST(BuildingSettings, NamesTheFaultyValue) {
  EXPECT_EQ(error_of(R"({"sketchstage": {"importance": 11}})"), "s.gltf: /nodes/3/extras/sketchstage/importance: value 11 is outside 1 to 10");
  EXPECT_EQ(error_of(R"({"sketchstage": {"importance": 2.5}})"), "s.gltf: /nodes/3/extras/sketchstage/importance: must be a whole number 1 to 10");
  EXPECT_EQ(error_of(R"({"sketchstage": {"deformation": {"bumps": [{"height": 1.5, "extent": 0.1, "amount": 0}]}}})"),
            "s.gltf: /nodes/3/extras/sketchstage/deformation/bumps/0/height: value 1.5 is outside 0 to 1");
  EXPECT_EQ(error_of(R"({"sketchstage": {"deformation": {"bumps": [{"height": 0.5}]}}})"),
            "s.gltf: /nodes/3/extras/sketchstage/deformation/bumps/0/extent: missing");
  EXPECT_EQ(error_of(R"({"sketchstage": {"deformation": {"stretch": "tall"}}})"),
            "s.gltf: /nodes/3/extras/sketchstage/deformation/stretch: expected a number");
  EXPECT_EQ(error_of(R"({"sketchstage": {"role": "tree"}})"), "s.gltf: /nodes/3/extras/sketchstage/role: must be \"building\" or \"scenery\"");
  EXPECT_EQ(error_of(R"({"sketchstage": 3})"), "s.gltf: /nodes/3/extras/sketchstage: expected an object");
}

TEST(BuildingSettings, WritesBackMergedAndReadsTheSameValues) {
  BuildingDeformation d;
  d.stretch = 0.75;
  d.twist_deg = 45;
  d.bumps.push_back({0.25, 0.1, -0.2});
  const std::string text = building_settings_json(R"({"sketchstage": {"role": "building", "note": "kept"}, "x": 1})", 9, d);
  const nlohmann::json s = nlohmann::json::parse(text);
  EXPECT_EQ(s["note"], "kept");
  const BuildingSettings back = read_building_settings("{\"sketchstage\": " + text + "}", "/nodes/0", "s.gltf");
  EXPECT_EQ(back.importance, 9);
  EXPECT_EQ(back.deformation, d);
}

}  // namespace
}  // namespace sks::game

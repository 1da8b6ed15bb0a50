#include "game/scene/presentation_scene.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gltf/gltf_error.hpp"
#include "tests/support/full_disk.hpp"
#include "tests/support/gltf_samples.hpp"

namespace sks::game {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class PresentationSceneTest : public test::SceneFolderTest {};

TEST(SceneryNames, FollowTheDocumentedRule) {
  for (const char* name : {"Ground", "Tree.012", "tree01", "swimming_pool", "Tennis Court 2", "garden_trees", "Plane"})
    EXPECT_TRUE(is_scenery_name(name)) << name;
  for (const char* name : {"condominium_3", "Cube", "round_tower_1", "Treehouse", "", "Building.001"})
    EXPECT_FALSE(is_scenery_name(name)) << name;
}

TEST_F(PresentationSceneTest, ClassifiesNodes) {
  json doc = test::quad_gltf();
  doc["nodes"].push_back({{"name", "ground"}, {"mesh", 0}});
  doc["nodes"].push_back({{"name", "tree"}, {"mesh", 0}, {"extras", {{"sketchstage", {{"importance", 2}}}}}});
  doc["nodes"].push_back({{"name", "kiosk"}, {"mesh", 0}, {"extras", {{"sketchstage", {{"role", "scenery"}}}}}});
  doc["nodes"].push_back({{"name", "second view"}, {"camera", 0}, {"translation", {0, 2, 9}}});
  doc["scenes"][0]["nodes"] = {0, 1, 2, 3, 4, 5};
  test::write_text(dir_ / "s.gltf", doc.dump());
  const PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  ASSERT_EQ(scene.buildings.size(), 2u);  // the tower, and the "tree" that has sketchstage extras
  EXPECT_EQ(scene.buildings[0].building.name, "tower");
  EXPECT_EQ(scene.buildings[1].building.importance, 2);
  ASSERT_EQ(scene.scenery.size(), 2u);
  EXPECT_EQ(scene.scenery[0].scenery.name, "ground");
  EXPECT_EQ(scene.scenery[1].scenery.name, "kiosk");
  ASSERT_EQ(scene.viewpoints.size(), 2u);
  EXPECT_EQ(scene.viewpoints[1].order, 1u);
  EXPECT_EQ(scene.viewpoints[1].position, glm::vec3(0, 2, 9));
  EXPECT_FALSE(scene.sun.from_file);
  EXPECT_EQ(scene.triangle_count(), 8u);
  EXPECT_EQ(scene_summary(scene), "6 nodes, 2 buildings, 2 scenery, 2 cameras, 0 lights (default sun), 8 triangles");
}

TEST_F(PresentationSceneTest, AFileWithoutCamerasGetsFramedViewpoints) {
  json doc = test::quad_gltf();  // one mesh node, no camera
  doc["nodes"] = json::array({doc["nodes"][0]});
  doc["scenes"][0]["nodes"] = {0};
  test::write_text(dir_ / "s.gltf", doc.dump());
  const PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  ASSERT_EQ(scene.viewpoints.size(), 5u);
  EXPECT_EQ(scene.viewpoints[0].name, "overview");
  EXPECT_EQ(scene_summary(scene),
            "1 node, 1 building, 0 scenery, 0 cameras (5 viewpoints framed: overview, front, right, back, left), 0 lights "
            "(default sun), 2 triangles");
}

TEST_F(PresentationSceneTest, TheScenesSiteSaysWhereOnEarthItStands) {
  json doc = test::quad_gltf();
  doc["scenes"][0]["extras"] = {{"sketchstage", {{"site", {{"latitude", 48.85}, {"longitude", 2.35}, {"north_deg", 12.5}}}}}};
  test::write_text(dir_ / "s.gltf", doc.dump());
  const PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  ASSERT_TRUE(scene.site.has_value());
  EXPECT_DOUBLE_EQ(scene.site->latitude_deg, 48.85);
  EXPECT_DOUBLE_EQ(scene.site->longitude_deg, 2.35);
  EXPECT_DOUBLE_EQ(scene.site->utc_offset_hours, 0.0) << "the nominal zone of 2.35 E";
  EXPECT_DOUBLE_EQ(scene.site->north_deg, 12.5);
  EXPECT_NE(scene_summary(scene).find(", at 48.85 N 2.35 E (UTC+0, north 12.5 degrees)"), std::string::npos) << scene_summary(scene);

  doc["scenes"][0]["extras"]["sketchstage"]["site"]["utc_offset_hours"] = -3.5;
  doc["scenes"][0]["extras"]["sketchstage"]["site"]["latitude"] = -33.9;
  test::write_text(dir_ / "s.gltf", doc.dump());
  EXPECT_DOUBLE_EQ(load_presentation_scene(dir_ / "s.gltf").site->utc_offset_hours, -3.5);
}

TEST_F(PresentationSceneTest, ABadSiteNamesThePlaceOfItsFault) {
  const std::vector<std::pair<json, std::string>> cases = {
      {{{"longitude", 2.35}}, "/scenes/0/extras/sketchstage/site/latitude: missing"},
      {{{"latitude", 95}, {"longitude", 2.35}}, "/scenes/0/extras/sketchstage/site/latitude: value 95 is outside -90 to 90"},
      {{{"latitude", 48}, {"longitude", "east"}}, "/scenes/0/extras/sketchstage/site/longitude: expected a number"},
      {{{"latitude", 48}, {"longitude", 2}, {"utc_offset_hours", 15}}, "/scenes/0/extras/sketchstage/site/utc_offset_hours: value 15 is outside -12 to 14"},
  };
  for (const auto& [site, fault] : cases) {
    json doc = test::quad_gltf();
    doc["scenes"][0]["extras"] = {{"sketchstage", {{"site", site}}}};
    test::write_text(dir_ / "s.gltf", doc.dump());
    try {
      load_presentation_scene(dir_ / "s.gltf");
      ADD_FAILURE() << "accepted " << site.dump();
    } catch (const gltf::GltfError& e) {
      EXPECT_NE(std::string(e.what()).find(fault), std::string::npos) << e.what();
    }
  }
}

TEST_F(PresentationSceneTest, TheSunIsTheFirstDirectionalLight) {
  json doc = test::quad_gltf();
  doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}}, {{"type", "directional"}, {"intensity", 2.5}}};
  // Rotated a quarter turn about x: local -z (the light's direction) becomes world -y.
  doc["nodes"].push_back({{"rotation", {-0.7071067811865476, 0, 0, 0.7071067811865476}},
                          {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  doc["scenes"][0]["nodes"] = {0, 1, 2};
  test::write_text(dir_ / "s.gltf", doc.dump());
  const PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  EXPECT_TRUE(scene.sun.from_file);
  EXPECT_EQ(scene.sun.intensity, 2.5f);
  EXPECT_NEAR(scene.sun.direction.y, -1.0f, 1e-6f);
  doc["nodes"][2]["extensions"]["KHR_lights_punctual"]["light"] = 7;
  test::write_text(dir_ / "s.gltf", doc.dump());
  EXPECT_THROW(load_presentation_scene(dir_ / "s.gltf"), gltf::GltfError);
}

TEST_F(PresentationSceneTest, SavingKeepsEditsAndEverythingElse) {
  json doc = test::quad_gltf();
  doc["nodes"][0]["extras"] = {{"blender_id", "abc"}};
  test::write_text(dir_ / "s.gltf", doc.dump(2));
  PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  scene.buildings[0].building.importance = 9;
  scene.buildings[0].building.deformation.bend_angle_deg = 25;
  scene.buildings[0].building.deformation.bumps.push_back({0.8, 0.15, 0.4});
  save_presentation_scene(scene, dir_ / "s.gltf", dir_ / "s.gltf");

  const PresentationScene again = load_presentation_scene(dir_ / "s.gltf");
  EXPECT_EQ(again.buildings[0].building.importance, 9);
  EXPECT_EQ(again.buildings[0].building.deformation, scene.buildings[0].building.deformation);
  EXPECT_EQ(again.buildings[0].mesh.positions, scene.buildings[0].mesh.positions);
  std::ifstream in(dir_ / "s.gltf");
  json saved = json::parse(in);
  EXPECT_EQ(saved["nodes"][0]["extras"]["blender_id"], "abc");
  saved["nodes"][0]["extras"].erase("sketchstage");
  EXPECT_EQ(saved, doc);
}

TEST_F(PresentationSceneTest, ASaveThatFillsTheDiskLeavesTheSceneAsItWas) {
  json doc = test::quad_gltf();
  doc["asset"]["extras"] = {{"padding", std::string(20000, 'x')}};  // a file bigger than the disk's room
  test::write_text(dir_ / "s.gltf", doc.dump(2));
  const std::string before = doc.dump(2);
  const auto files = [&] {
    std::vector<fs::path> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<fs::path> files_before = files();
  PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  scene.buildings[0].building.deformation.stretch = 1.5;
  {
    const test::FullDisk full(8192);
    EXPECT_THROW(save_presentation_scene(scene, dir_ / "s.gltf", dir_ / "s.gltf"), std::runtime_error);
  }
  std::ifstream in(dir_ / "s.gltf", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), before);
  EXPECT_EQ(files(), files_before) << "no temporary is left behind";
}

TEST(PresentationSceneShared, KhronosDuckHasItsCamera) {
  const fs::path duck = test::shared_gltf_dir() / "positive" / "Duck" / "glTF" / "Duck.gltf";
  if (!fs::exists(duck)) GTEST_SKIP() << "no glTF samples at " << duck.string();
  const PresentationScene scene = load_presentation_scene(duck);
  EXPECT_EQ(scene.buildings.size(), 1u);
  EXPECT_EQ(scene.viewpoints.size(), 1u);
  EXPECT_EQ(scene.triangle_count(), 4212u);
}

}  // namespace
}  // namespace sks::game

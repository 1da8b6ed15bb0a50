#include "game/presentation/scene/presentation_scene.hpp"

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
  EXPECT_EQ(scene_summary(scene), "6 nodes, 2 buildings, 2 scenery, 2 cameras, 0 lights (default sun), 8 triangles (2 in 1 shape)");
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
  EXPECT_EQ(world_positions(again.buildings[0].mesh), world_positions(scene.buildings[0].mesh));
  std::ifstream in(dir_ / "s.gltf");
  json saved = json::parse(in);
  EXPECT_EQ(saved["nodes"][0]["extras"]["blender_id"], "abc");
  saved["nodes"][0]["extras"].erase("sketchstage");
  EXPECT_EQ(saved, doc);
}

// The lines of a text file.
std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Three towers in a file indented as Blender writes it (4 spaces), the first with extras whose
// keys are not in alphabetical order.
nlohmann::ordered_json three_towers() {
  nlohmann::ordered_json doc = test::quad_gltf();
  doc["nodes"] = {{{"name", "tower_a"}, {"mesh", 0}, {"extras", {{"zeta", 1}, {"alpha", 2}}}},
                  {{"name", "tower_b"}, {"mesh", 0}, {"translation", {20, 0, 0}}},
                  {{"name", "tower_c"}, {"mesh", 0}, {"translation", {40, 0, 0}}}};
  doc["scenes"][0]["nodes"] = {0, 1, 2};
  return doc;
}

TEST_F(PresentationSceneTest, SavingAnUntouchedSceneChangesNoByte) {
  test::write_text(dir_ / "s.gltf", three_towers().dump(4) + "\n");
  const PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  save_presentation_scene(scene, dir_ / "s.gltf", dir_ / "t.gltf");
  EXPECT_EQ(lines_of(dir_ / "t.gltf"), lines_of(dir_ / "s.gltf"));
  save_presentation_scene(load_presentation_scene(dir_ / "t.gltf"), dir_ / "t.gltf", dir_ / "u.gltf");
  EXPECT_EQ(lines_of(dir_ / "u.gltf"), lines_of(dir_ / "t.gltf"));
}

TEST_F(PresentationSceneTest, OneChangedBuildingChangesOnlyItsNodesLines) {
  test::write_text(dir_ / "s.gltf", three_towers().dump(4) + "\n");
  PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  scene.buildings[1].building.importance = 8;
  save_presentation_scene(scene, dir_ / "s.gltf", dir_ / "t.gltf");
  const std::vector<std::string> before = lines_of(dir_ / "s.gltf"), after = lines_of(dir_ / "t.gltf");
  // The lines that differ: from the first that does to the last, counted from each end.
  std::size_t head = 0, tail = 0;
  while (head < before.size() && head < after.size() && before[head] == after[head]) ++head;
  while (tail < before.size() - head && tail < after.size() - head && before[before.size() - 1 - tail] == after[after.size() - 1 - tail]) ++tail;
  EXPECT_LE(before.size() - head - tail, 1u) << "only the member before the new one changes (it gains a comma)";
  const auto tower = [&](const char* name) {
    return std::find_if(after.begin(), after.end(), [&](const std::string& l) { return l.find(name) != std::string::npos; }) - after.begin();
  };
  EXPECT_GT(static_cast<std::ptrdiff_t>(head), tower("tower_b")) << "the change starts in tower_b's node";
  EXPECT_LT(static_cast<std::ptrdiff_t>(after.size() - tail), tower("tower_c")) << "and ends before tower_c's";
  const PresentationScene again = load_presentation_scene(dir_ / "t.gltf");
  EXPECT_EQ(again.buildings[1].building.importance, 8);
  EXPECT_EQ(again.buildings[0].building.importance, scene.buildings[0].building.importance);
}

TEST_F(PresentationSceneTest, AChangedBuildingKeepsItsExtrasKeysInTheirOrder) {
  test::write_text(dir_ / "s.gltf", three_towers().dump(4) + "\n");
  PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  EXPECT_LT(scene.buildings[0].extras_json.find("zeta"), scene.buildings[0].extras_json.find("alpha")) << "as the file has them";
  scene.buildings[0].building.importance = 2;
  save_presentation_scene(scene, dir_ / "s.gltf", dir_ / "s.gltf");
  std::ifstream in(dir_ / "s.gltf");
  const nlohmann::ordered_json saved = nlohmann::ordered_json::parse(in);
  std::vector<std::string> keys;
  for (const auto& [key, value] : saved["nodes"][0]["extras"].items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"zeta", "alpha", "sketchstage"}));
  EXPECT_FALSE(saved["nodes"][1].contains("extras")) << "untouched buildings gain no block";
}

TEST_F(PresentationSceneTest, InstancesOfAMeshAreScenery) {
  test::write_text(dir_ / "s.gltf", test::instanced_quad_gltf({0, 0, 0, 5, 0, 0}).dump());
  const PresentationScene scene = load_presentation_scene(dir_ / "s.gltf");
  EXPECT_TRUE(scene.buildings.empty());
  ASSERT_EQ(scene.scenery.size(), 2u);
  EXPECT_EQ(scene.scenery[1].mesh.world_position(0), glm::vec3(15, 0, 0));
  EXPECT_EQ(scene.scenery[0].mesh.shape, scene.scenery[1].mesh.shape) << "the instances share one shape";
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

#include "tools/demo_site/demo_site.hpp"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "game/presentation/scene/presentation_scene.hpp"

namespace sks::demo_site {
namespace {

const std::filesystem::path shipped = std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets" / "scenes" / "demo_site.gltf";

TEST(DemoSite, TheShippedSiteHasTheThesisScene) {
  const game::PresentationScene scene = game::load_presentation_scene(shipped);
  int condominiums = 0;
  int round_towers = 0;
  int important = 0;
  for (const game::SceneBuilding& b : scene.buildings) {
    condominiums += b.building.name.rfind("condominium_", 0) == 0;
    round_towers += b.building.name.rfind("round_tower_", 0) == 0;
    important += b.building.importance >= 8;
  }
  EXPECT_EQ(condominiums, 13);
  EXPECT_GE(round_towers, 2);
  EXPECT_GE(important, 2);
  std::vector<std::string> scenery;
  for (const game::SceneScenery& s : scene.scenery) scenery.push_back(s.scenery.name);
  for (const char* name : {"ground", "pond", "swimming_pool", "tennis_court_1", "playground", "garden", "garden_trees"})
    EXPECT_NE(std::find(scenery.begin(), scenery.end(), name), scenery.end()) << name;
  EXPECT_GE(scene.viewpoints.size(), 3u);
  EXPECT_TRUE(scene.sun.from_file);
  EXPECT_LT(scene.sun.direction.y, -0.5f);  // from above
  EXPECT_LT(std::filesystem::file_size(shipped) + std::filesystem::file_size(std::filesystem::path(shipped).replace_extension(".bin")),
            2u << 20);
}

TEST(DemoSite, BuildingsHaveRingsToBendAlong) {
  const game::PresentationScene scene = game::load_presentation_scene(shipped);
  for (const game::SceneBuilding& b : scene.buildings) {
    std::vector<float> heights;
    for (const glm::vec3& p : world_positions(b.mesh)) heights.push_back(p.y);
    std::sort(heights.begin(), heights.end());
    heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
    EXPECT_GE(heights.size(), 25u) << b.building.name;  // 24 bands: 25 distinct heights
  }
}

TEST(DemoSite, TheGeneratorReproducesTheShippedFiles) {
  const DemoSiteFiles files = make_demo_site("demo_site.bin");
  const std::vector<std::uint8_t> gltf = read_whole_file(shipped);
  EXPECT_EQ(std::string(gltf.begin(), gltf.end()), files.gltf)
      << "run: build/gcc-release/tools/demo_site/make_demo_site assets/scenes/demo_site.gltf";
  EXPECT_EQ(read_whole_file(std::filesystem::path(shipped).replace_extension(".bin")), files.bin);
}

}  // namespace
}  // namespace sks::demo_site

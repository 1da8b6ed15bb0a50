// `sketchstage present --script`: the presented site saved anywhere, as .gltf or .glb, opens
// again; a save that cannot succeed is refused before the presentation is played.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "game/commands/commands.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::game {
namespace {

namespace fs = std::filesystem;

PresentOptions walkthrough(const fs::path& save) {
  PresentOptions o;
  o.scene_path = std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scenes/demo_site.gltf";
  o.script_path = std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scripts/presentation_walkthrough.txt";
  o.headless = true;
  o.save_path = save.string();
  return o;
}

double stretch_of(const PresentationScene& scene, const std::string& name) {
  for (const SceneBuilding& b : scene.buildings)
    if (b.building.name == name) return b.building.deformation.stretch;
  return 0.0;
}

TEST(PresentCommand, ThePresentedSiteSavedInAnotherFolderOpensThereAsGltfAndAsGlb) {
  test::TempDir dir;
  fs::create_directories(dir / "talks");
  for (const char* name : {"presented.gltf", "presented.glb"}) {
    const fs::path saved = dir / "talks" / name;
    ASSERT_EQ(run_present_script(walkthrough(saved)), 0);
    PresentationScene scene;
    ASSERT_NO_THROW(scene = load_presentation_scene(saved)) << name;
    EXPECT_GT(stretch_of(scene, "condominium_5"), 1.1) << name << ": the walkthrough's stretch is in it";
  }
  EXPECT_TRUE(fs::exists(dir / "talks" / "demo_site.bin")) << "the .gltf's buffer went beside it";
}

TEST(PresentCommand, ASaveIntoAMissingFolderIsRefusedBeforeThePresentationPlays) {
  test::TempDir dir;
  try {
    run_present_script(walkthrough(dir / "gone" / "presented.gltf"));
    FAIL() << "played";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("presented.gltf: no such folder"), std::string::npos) << e.what();
  }
  try {
    run_present_script(walkthrough(dir / "presented.png"));
    FAIL() << "played";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a scene is saved as .gltf or .glb"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sks::game

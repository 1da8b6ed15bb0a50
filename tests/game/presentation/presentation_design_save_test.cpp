// The presentation's design mode, saved and shaped again (issue 20): a designed building saved
// into the scene opens again with its footprint and deformation; B on a designed building (one
// designed in this session, one from a saved site, one `site add` made) brings its footprint back
// to shape, and raising replaces its rest shape with its deformation kept; saving over a file that
// changed since it opened is refused and leaves it whole.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "components/contour.hpp"
#include "components/ground_design.hpp"
#include "components/selected.hpp"
#include "components/shown_deformation.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "game/commands/commands.hpp"
#include "systems/building/raised_mesh.hpp"
#include "systems/camera/camera_system.hpp"
#include "systems/render/presentation_hud.hpp"
#include "systems/studio/contour_document.hpp"
#include "systems/studio/initial_shape.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/presentation/design_test_support.hpp"

namespace sks::game {
namespace {

using test::buildings_in;
using test::demo;
using test::design_a_footprint;
using test::enter_design;
using test::pen_stroke;
using test::play;
using test::roof_area;
using test::Script;
using test::state_of;

// Designed, raised and bent: the building the presenter made, as the World holds it.
ecs::Entity design_raise_and_bend(Simulation& s) {
  design_a_footprint(s);
  Script raise(s);
  raise.key("B");
  raise.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  play(s, raise.done());
  const ecs::Entity raised = s.world().find_pool<DrawnBuilding>()->entities().front();
  s.world().get<Building>(raised).deformation.bend_angle_deg = 25.0;  // as a sideways stroke leaves it
  return raised;
}

TEST(PresentationDesign, SavedTheBuildingOpensAgainWithItsFootprintAndDeformation) {
  test::TempDir dir;
  Simulation s = demo();
  const ecs::Entity raised = design_raise_and_bend(s);
  const PresentationScene loaded = load_presentation_scene(test::demo_site_path());
  const PresentationScene presented = presented_scene(loaded, s.world());
  ASSERT_EQ(presented.designed.size(), 1u);
  save_presentation_scene(presented, test::demo_site_path(), dir / "designed.gltf");
  const PresentationScene reopened = load_presentation_scene(dir / "designed.gltf");
  EXPECT_EQ(reopened.buildings.size(), loaded.buildings.size() + 1);
  const SceneBuilding* building = test::building_named(reopened, "designed 1");
  ASSERT_NE(building, nullptr);
  EXPECT_EQ(building->building.deformation.bend_angle_deg, 25.0);
  EXPECT_EQ(building->building.importance, s.world().read<Building>(raised).importance);
  const SceneMesh& now = s.world().read<SceneMesh>(raised);
  EXPECT_NEAR(building->mesh.lo.x, now.lo.x, 1e-3f);
  EXPECT_NEAR(building->mesh.hi.z, now.hi.z, 1e-3f);
  EXPECT_NEAR(building->mesh.hi.y, now.hi.y, 1e-3f);
  // Its extras hold the footprint it was raised from, the skeleton the studio's operators made.
  const nlohmann::json drawn = nlohmann::json::parse(building->extras_json)["sketchstage"]["drawn"];
  EXPECT_EQ(drawn["kind"], "footprint");
  const contour::ContourDocument document = contour::parse_document(drawn["document"].dump(), "extras");
  const Skeleton& designed = s.world().read<DrawnBuilding>(raised).footprint;
  ASSERT_EQ(document.skeleton.nodes.size(), designed.nodes.size());
  for (std::size_t i = 0; i < designed.nodes.size(); ++i) EXPECT_EQ(document.skeleton.nodes[i].position, designed.nodes[i].position);
  // Saved again from the file it was opened from, it is added once, not twice.
  save_presentation_scene(presented, test::demo_site_path(), dir / "again.gltf");
  EXPECT_EQ(load_presentation_scene(dir / "again.gltf").buildings.size(), loaded.buildings.size() + 1);
}

TEST(PresentationDesign, SavingOverAFileThatHasChangedSinceItOpenedIsRefusedAndLeavesItWhole) {
  test::TempDir dir;
  std::filesystem::copy_file(test::demo_site_path(), dir / "site.gltf");
  std::filesystem::copy_file(test::demo_site_path().parent_path() / "demo_site.bin", dir / "demo_site.bin");
  Simulation s = demo();
  design_raise_and_bend(s);
  const PresentationScene loaded = load_presentation_scene(dir / "site.gltf");
  const PresentationScene presented = presented_scene(loaded, s.world());
  save_presentation_scene(presented, dir / "site.gltf", dir / "site.gltf");
  const std::vector<std::uint8_t> once = read_whole_file(dir / "site.gltf");
  try {
    save_presentation_scene(presented, dir / "site.gltf", dir / "site.gltf");
    ADD_FAILURE() << "saved the designed building a second time";
  } catch (const gltf::GltfError& e) {
    EXPECT_NE(std::string(e.what()).find("site.gltf: /nodes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("another file"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_whole_file(dir / "site.gltf"), once);
  EXPECT_EQ(load_presentation_scene(dir / "site.gltf").buildings.size(), loaded.buildings.size() + 1);
}

// B on the selected designed building, its footprint grown to the south, B again.
void reshape_selected(Simulation& s) {
  enter_design(s);
  Script grow(s);
  pen_stroke(grow, {640, 380}, {640, 560});
  grow.key("B");
  grow.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  play(s, grow.done());
}

TEST(PresentationDesign, BOnADesignedBuildingShapesItsFootprintAgainAndItsDeformationStays) {
  Simulation s = demo();
  const ecs::Entity raised = design_raise_and_bend(s);
  const std::size_t count = buildings_in(s);
  const double floor_before = roof_area(s.world().read<SceneMesh>(raised));
  const glm::mat4 placed = s.world().read<SceneMesh>(raised).transform;
  const std::size_t nodes_before = s.world().read<DrawnBuilding>(raised).footprint.nodes.size();
  enter_design(s);
  const GroundDesign* design = s.world().read_singleton<GroundDesign>();
  ASSERT_NE(design, nullptr);
  EXPECT_EQ(design->reshaping, raised);
  EXPECT_EQ(design->centre, s.world().read<DrawnBuilding>(raised).at) << "the top view is centred on it";
  ASSERT_NE(s.world().read_singleton<Contour>(), nullptr) << "its footprint is back without a touch";
  EXPECT_NEAR(building::footprint_area(*s.world().read_singleton<Contour>()) * design->metres_per_pixel * design->metres_per_pixel,
              floor_before, 0.01 * floor_before);
  Script grow(s);
  pen_stroke(grow, {640, 380}, {640, 560});
  grow.key("B");
  grow.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  play(s, grow.done());
  EXPECT_EQ(buildings_in(s), count) << "the same building, not another";
  EXPECT_GT(roof_area(s.world().read<SceneMesh>(raised)), 1.2 * floor_before);
  EXPECT_GT(s.world().read<DrawnBuilding>(raised).footprint.nodes.size(), nodes_before);
  EXPECT_EQ(s.world().read<SceneMesh>(raised).transform, placed) << "its origin stays where it stood";
  EXPECT_EQ(s.world().read<Building>(raised).deformation.bend_angle_deg, 25.0);
  EXPECT_EQ(s.world().read<ShownDeformation>(raised).deformation, s.world().read<Building>(raised).deformation);
  EXPECT_TRUE(s.world().has<Selected>(raised));
  EXPECT_EQ(state_of(s), PresentationState::sketch) << render::presentation_hud_line(s.world());
}

TEST(PresentationDesign, ASavedDesignedBuildingIsShapedAgainWhenTheSiteIsOpenedAgain) {
  test::TempDir dir;
  Simulation first = demo();
  design_raise_and_bend(first);
  save_presentation_scene(presented_scene(load_presentation_scene(test::demo_site_path()), first.world()), test::demo_site_path(),
                          dir / "designed.gltf");
  const PresentationScene saved = load_presentation_scene(dir / "designed.gltf");
  Simulation s = make_presentation_simulation(0, saved, test::shipped_gestures());
  ASSERT_EQ(s.world().find_pool<DrawnBuilding>()->size(), 1u) << "the reopened site knows what it was drawn as";
  const ecs::Entity building = s.world().find_pool<DrawnBuilding>()->entities().front();
  EXPECT_EQ(s.world().read<Building>(building).name, "designed 1");
  const double floor_before = roof_area(s.world().read<SceneMesh>(building));
  s.world().emplace<Selected>(building, Selected{0});
  reshape_selected(s);
  const double floor_after = roof_area(s.world().read<SceneMesh>(building));
  EXPECT_GT(floor_after, 1.2 * floor_before);
  // Saved again: the same node with the new shape and footprint, the bend kept.
  const PresentationScene presented = presented_scene(saved, s.world());
  ASSERT_EQ(presented.designed.size(), 1u);
  EXPECT_TRUE(presented.designed.front().replaces_node.has_value());
  save_presentation_scene(presented, dir / "designed.gltf", dir / "again.gltf");
  const PresentationScene again = load_presentation_scene(dir / "again.gltf");
  EXPECT_EQ(again.buildings.size(), saved.buildings.size());
  EXPECT_EQ(again.file_node_count, saved.file_node_count);
  const SceneBuilding* reshaped = test::building_named(again, "designed 1");
  ASSERT_NE(reshaped, nullptr);
  EXPECT_NEAR(roof_area(reshaped->mesh), floor_after, 1e-3 * floor_after);
  EXPECT_EQ(reshaped->building.deformation.bend_angle_deg, 25.0);
  ASSERT_TRUE(reshaped->drawn.has_value());
  EXPECT_EQ(reshaped->drawn->skeleton.nodes.size(), s.world().read<DrawnBuilding>(building).footprint.nodes.size());
}

TEST(PresentationDesign, ASavedRoundTowerOpensAsAProfileAndIsShapedAgainAsOne) {
  test::TempDir dir;
  Simulation first = demo();
  enter_design(first);
  Script shape(first);
  shape.key("R");
  shape.tap({640, 360});
  pen_stroke(shape, {640, 350}, {640, 250});
  shape.key("B");
  shape.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  play(first, shape.done());
  save_presentation_scene(presented_scene(load_presentation_scene(test::demo_site_path()), first.world()), test::demo_site_path(),
                          dir / "tower.gltf");
  const PresentationScene saved = load_presentation_scene(dir / "tower.gltf");
  const SceneBuilding* tower = test::building_named(saved, "designed 1");
  ASSERT_NE(tower, nullptr);
  ASSERT_TRUE(tower->drawn.has_value());
  EXPECT_TRUE(tower->drawn->profile);
  EXPECT_FALSE(tower->drawn->height.has_value()) << "a profile's height is its own";
  Simulation s = make_presentation_simulation(0, saved, test::shipped_gestures());
  const ecs::Entity building = s.world().find_pool<DrawnBuilding>()->entities().front();
  const float tall_before = s.world().read<SceneMesh>(building).hi.y;
  s.world().emplace<Selected>(building, Selected{0});
  enter_design(s);
  EXPECT_TRUE(s.world().read_singleton<GroundDesign>()->profile) << "shaped again as what it was drawn as";
  Script taller(s);
  pen_stroke(taller, {640, 250}, {640, 60});  // from inside its top, upward
  taller.key("B");
  taller.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  play(s, taller.done());
  EXPECT_GT(s.world().read<SceneMesh>(building).hi.y, tall_before + 5.0f) << render::presentation_hud_line(s.world());
  // R in design mode turns it into a footprint, raised to the site's height: it is one from then on.
  ASSERT_TRUE(s.world().has<Selected>(building)) << "selected again after it was raised";
  enter_design(s);
  Script footprint(s);
  footprint.key("R");
  footprint.key("B");
  play(s, footprint.done());
  EXPECT_FALSE(s.world().read<DrawnBuilding>(building).profile);
  EXPECT_GT(s.world().read<DrawnBuilding>(building).height, 0.0);
  EXPECT_NEAR(s.world().read<SceneMesh>(building).hi.y, s.world().read<DrawnBuilding>(building).height, 1e-3);
}

TEST(PresentationDesign, ABuildingAddedBySiteAddIsShapedAgainInDesignMode) {
  test::TempDir dir;
  const std::filesystem::path shape = dir / "oval.json";
  contour::save_document({contour::initial_skeleton(), {}}, shape.string());
  SiteAddOptions add;
  add.site_path = test::demo_site_path().string();
  add.shape_path = shape.string();
  add.x = 10.0;
  add.z = -20.0;
  add.out_path = (dir / "site.gltf").string();
  ASSERT_EQ(run_site_add(add), 0);
  Simulation s = make_presentation_simulation(0, load_presentation_scene(dir / "site.gltf"), test::shipped_gestures());
  ASSERT_EQ(s.world().find_pool<DrawnBuilding>()->size(), 1u);
  const ecs::Entity building = s.world().find_pool<DrawnBuilding>()->entities().front();
  EXPECT_EQ(s.world().read<DrawnBuilding>(building).at, glm::dvec2(10.0, -20.0));
  const double floor_before = roof_area(s.world().read<SceneMesh>(building));
  s.world().emplace<Selected>(building, Selected{0});
  reshape_selected(s);
  EXPECT_GT(roof_area(s.world().read<SceneMesh>(building)), 1.1 * floor_before);
}

}  // namespace
}  // namespace sks::game

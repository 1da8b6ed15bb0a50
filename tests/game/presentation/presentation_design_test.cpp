// The presentation's design mode end to end, scripted on the demo site (issue 20): B goes to a top
// view, a touch places the studio's oval on the ground, the studio's operators shape it, B raises
// it into a building that is selected and deforms like the others; undo there is the studio's;
// and the whole session's journal verifies bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "components/automatic_layout.hpp"
#include "components/building.hpp"
#include "components/contour.hpp"
#include "components/drawn_building.hpp"
#include "components/ground_design.hpp"
#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "components/scene_mesh.hpp"
#include "components/selected.hpp"
#include "components/skeleton.hpp"
#include "components/shown_deformation.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/sim/verify.hpp"
#include "game/presentation/presentation_session.hpp"
#include "game/session_input.hpp"
#include "systems/building/footprint_design_system.hpp"
#include "systems/building/raised_mesh.hpp"
#include "systems/camera/camera_system.hpp"
#include "systems/presentation/screen_projection.hpp"
#include "systems/render/presentation_hud.hpp"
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

TEST(PresentationDesign, BGoesToATopViewOfTheGroundUnderTheViewsCentre) {
  Simulation s = demo();
  enter_design(s);
  EXPECT_EQ(state_of(s), PresentationState::design) << render::presentation_hud_line(s.world());
  const GroundDesign* design = s.world().read_singleton<GroundDesign>();
  ASSERT_NE(design, nullptr);
  const PresentationCamera& camera = *s.world().read_singleton<PresentationCamera>();
  EXPECT_FALSE(camera.moving());
  const presentation::ScreenProjection projection(camera);
  EXPECT_LT(projection.forward().y, -0.9999) << "looks straight down";
  EXPECT_LT(projection.up().z, -0.9999) << "north up";
  // Every canvas pixel is the ground point the design says: the footprint's metres are the view's.
  for (const glm::dvec2 pixel : {glm::dvec2(640, 360), glm::dvec2(100, 80), glm::dvec2(1200, 700)}) {
    const glm::dvec3 from = projection.ray_origin(pixel), along = projection.ray_direction(pixel);
    const glm::dvec3 hit = from + along * (-from.y / along.y);
    const glm::dvec2 said = ground_at(*design, pixel);
    EXPECT_NEAR(hit.x, said.x, 0.01);
    EXPECT_NEAR(hit.z, said.y, 0.01);
  }
  EXPECT_EQ(s.world().read_singleton<Skeleton>(), nullptr) << "no footprint before the pen touches the ground";
}

TEST(PresentationDesign, ATouchPlacesTheStudiosOvalSizedInMetresAndAStrokeFromInsideGrowsIt) {
  Simulation s = demo();
  enter_design(s);
  Script place(s);
  place.tap({600, 360});
  play(s, place.done());
  const Skeleton* skeleton = s.world().read_singleton<Skeleton>();
  ASSERT_NE(skeleton, nullptr);
  ASSERT_EQ(skeleton->nodes.size(), 2u);
  const double mpp = s.world().read_singleton<GroundDesign>()->metres_per_pixel;
  // Sized in metres: the contour, not the skeleton, spans 24 m by 16 m around the touch.
  const Contour* contour = s.world().read_singleton<Contour>();
  ASSERT_NE(contour, nullptr);
  ASSERT_EQ(contour->loops.size(), 1u);
  glm::dvec2 low(1e9), high(-1e9);
  for (const glm::vec2 p : contour->loops.front().points) {
    low = glm::min(low, glm::dvec2(p));
    high = glm::max(high, glm::dvec2(p));
  }
  EXPECT_NEAR((high.x - low.x) * mpp, systems::new_footprint_length, 0.02 * systems::new_footprint_length);
  EXPECT_NEAR((high.y - low.y) * mpp, systems::new_footprint_width, 0.02 * systems::new_footprint_width);
  EXPECT_NEAR(0.5 * (low.x + high.x), 600.0, 1.0);
  EXPECT_NEAR(0.5 * (low.y + high.y), 360.0, 1.0);
  Script grow(s);
  pen_stroke(grow, {610, 360}, {610, 160});
  play(s, grow.done());
  EXPECT_GT(s.world().read_singleton<Skeleton>()->nodes.size(), 2u) << render::presentation_hud_line(s.world());
}

TEST(PresentationDesign, BAgainRaisesItIntoASelectedBuildingWhoseFloorIsTheFootprint) {
  Simulation s = demo();
  const std::size_t before = buildings_in(s);
  design_a_footprint(s);
  const Contour footprint = *s.world().read_singleton<Contour>();
  const GroundDesign design = *s.world().read_singleton<GroundDesign>();
  Script raise(s);
  raise.key("B");
  play(s, raise.done());
  EXPECT_EQ(buildings_in(s), before + 1);
  EXPECT_EQ(s.world().read_singleton<GroundDesign>(), nullptr);
  EXPECT_EQ(s.world().read_singleton<Skeleton>(), nullptr) << "the studio's components go with the design";
  EXPECT_EQ(state_of(s), PresentationState::sketch) << render::presentation_hud_line(s.world());
  const ecs::Entity raised = s.world().find_pool<DrawnBuilding>()->entities().front();
  EXPECT_TRUE(s.world().has<Selected>(raised));
  const Building& building = s.world().read<Building>(raised);
  EXPECT_EQ(building.node, unsaved_node);
  EXPECT_EQ(building.name, "designed 1");
  // The floor: the roof's triangles (normals up) cover the footprint's area in square metres.
  const SceneMesh& mesh = s.world().read<SceneMesh>(raised);
  const double roof = roof_area(mesh);
  const double footprint_m2 = building::footprint_area(footprint) * design.metres_per_pixel * design.metres_per_pixel;
  EXPECT_NEAR(roof, footprint_m2, 0.01 * footprint_m2);
  // It stands where it was drawn: its box's middle under the footprint's on the design's ground.
  EXPECT_NEAR(mesh.lo.y, 0.0f, 1e-4f);
  const glm::dvec2 middle = ground_at(design, glm::dvec2(640, 300));
  EXPECT_NEAR(0.5 * (mesh.lo.x + mesh.hi.x), middle.x, 4.0);
}

TEST(PresentationDesign, RMakesTheShapeASideProfileRevolvedIntoARoundTower) {
  Simulation s = demo();
  enter_design(s);
  Script shape(s);
  shape.key("R");
  shape.tap({640, 360});
  pen_stroke(shape, {640, 350}, {640, 120});  // the profile grown upward: a tower
  shape.key("B");
  play(s, shape.done());
  ASSERT_EQ(s.world().find_pool<DrawnBuilding>()->size(), 1u);
  const ecs::Entity tower = s.world().find_pool<DrawnBuilding>()->entities().front();
  EXPECT_TRUE(s.world().read<DrawnBuilding>(tower).profile);
  const SceneMesh& mesh = s.world().read<SceneMesh>(tower);
  // Round: as wide along x as along z; as tall as the profile drawn (the oval's 8 m below the touch, the stroke's 230 px up).
  EXPECT_NEAR(mesh.hi.x - mesh.lo.x, mesh.hi.z - mesh.lo.z, 0.02 * (mesh.hi.x - mesh.lo.x));
  EXPECT_GT(mesh.hi.y - mesh.lo.y, 35.0);
  EXPECT_NEAR(mesh.lo.y, 0.0f, 1e-4f);
}

TEST(PresentationDesign, UndoThereIsTheStudiosAndTheCameraStaysOnTheTopView) {
  Simulation s = demo();
  design_a_footprint(s);
  const PresentationCamera top = *s.world().read_singleton<PresentationCamera>();
  ASSERT_GT(s.world().read_singleton<Skeleton>()->nodes.size(), 2u);
  Script keys(s);
  keys.key("Z ctrl");
  keys.key("right");
  keys.key("N");
  keys.wait(20);
  play(s, keys.done());
  EXPECT_EQ(s.world().read_singleton<Skeleton>()->nodes.size(), 2u) << "the branch is undone, back to the oval";
  EXPECT_EQ(s.world().read_singleton<PresentationMode>()->history.size(), 0u);
  EXPECT_EQ(s.world().read_singleton<PresentationCamera>()->position, top.position) << "the walkthrough's keys wait";
  EXPECT_EQ(state_of(s), PresentationState::design);
  Script redo(s);
  redo.key("Z ctrl shift");
  play(s, redo.done());
  EXPECT_GT(s.world().read_singleton<Skeleton>()->nodes.size(), 2u);
}

TEST(PresentationDesign, EscapeLeavesWithoutABuildingAndTheCameraGoesBack) {
  Simulation s = demo();
  const std::size_t before = buildings_in(s);
  const PresentationCamera start = *s.world().read_singleton<PresentationCamera>();
  design_a_footprint(s);
  Script leave(s);
  leave.key("escape");
  leave.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  play(s, leave.done());
  EXPECT_EQ(buildings_in(s), before);
  EXPECT_EQ(s.world().read_singleton<GroundDesign>(), nullptr);
  EXPECT_EQ(s.world().read_singleton<Contour>(), nullptr);
  EXPECT_EQ(state_of(s), PresentationState::viewing);
  EXPECT_EQ(s.world().read_singleton<PresentationCamera>()->position, start.position);
}

TEST(PresentationDesign, BWithNothingDrawnLeavesAndSaysSo) {
  Simulation s = demo();
  const std::size_t before = buildings_in(s);
  enter_design(s);
  Script leave(s);
  leave.key("B");
  play(s, leave.done());
  EXPECT_EQ(buildings_in(s), before);
  EXPECT_EQ(state_of(s), PresentationState::viewing);
  EXPECT_NE(render::presentation_hud_line(s.world()).find("no footprint"), std::string::npos) << render::presentation_hud_line(s.world());
}

TEST(PresentationDesign, TheRaisedBuildingStretchesAndBendsLikeTheOthers) {
  Simulation s = demo();
  design_a_footprint(s);
  Script raise(s);
  raise.key("B");
  raise.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  play(s, raise.done());
  const ecs::Entity raised = s.world().find_pool<DrawnBuilding>()->entities().front();
  const test::Target t = [&] {
    const presentation::IdBuffer ids(s.world());
    test::Target found;
    found.entity = raised;
    for (int y = 0; y < ids.height(); ++y)
      for (int x = 0; x < ids.width(); ++x)
        if (ids.at(x, y) < ids.buildings().size() && ids.buildings()[ids.at(x, y)].entity == raised) {
          found.low = glm::min(found.low, glm::dvec2(4 * x + 2, 4 * y + 2));
          found.high = glm::max(found.high, glm::dvec2(4 * x + 2, 4 * y + 2));
          ++found.visible;
        }
    return found;
  }();
  ASSERT_GT(t.visible, 20u) << "the new building is in view from the viewpoint the design started from";
  Script stretch(s);
  stretch.line(t.centre() + glm::dvec2(0, 30), t.centre() - glm::dvec2(0, 90));
  stretch.line(t.centre() - glm::dvec2(60, 0), t.centre() + glm::dvec2(60, 0));
  play(s, stretch.done());
  const BuildingDeformation& d = s.world().read<Building>(raised).deformation;
  EXPECT_GT(d.stretch, 1.1) << render::presentation_hud_line(s.world());
  EXPECT_GT(d.bend_angle_deg, 10.0) << render::presentation_hud_line(s.world());
  EXPECT_EQ(s.world().read<ShownDeformation>(raised).deformation, d);
  // The automatic layout measures it and moves it like the others.
  Script layout(s);
  layout.key("L");
  layout.wait(10);
  play(s, layout.done());
  const AutomaticLayout* running = s.world().read_singleton<AutomaticLayout>();
  ASSERT_NE(running, nullptr);
  bool measured = false;
  for (const LayoutBody& body : running->bodies) measured = measured || body.entity == raised;
  EXPECT_TRUE(measured) << "the raised building is one of the layout's bodies";
}

TEST(PresentationDesign, AWholeDesignSessionVerifiesBitForBit) {
  test::TempDir dir;
  const std::filesystem::path journal_path = dir / "design.ssrec";
  Simulation s = demo();
  Script script(s);
  script.key("B");
  script.wait(static_cast<int>(systems::camera_move_ticks) + 5);
  script.tap({640, 360});
  pen_stroke(script, {650, 360}, {650, 180});
  pen_stroke(script, {560, 470}, {700, 470});  // carving from outside
  script.key("Z ctrl");
  script.key("B");
  script.wait(100);
  test::record_presentation(s, test::demo_site_path(), script.done(), journal_path);
  ASSERT_NE(s.world().find_pool<DrawnBuilding>()->size(), 0u);
  test::expect_verifies(journal_path);
}

}  // namespace
}  // namespace sks::game

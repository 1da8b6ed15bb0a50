// The presentation end to end, scripted: on the demo site from its first viewpoint, select a
// building and stretch, bend, twist, inflate and deflate it with strokes, walk to the next
// viewpoint with a chevron, each checked in the World; and the whole presentation's journal
// verifies bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "components/selected.hpp"
#include "components/shown_deformation.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/input/script.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/sim/verify.hpp"
#include "game/presentation/presentation_session.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_input.hpp"
#include "systems/camera/camera_system.hpp"
#include "systems/render/presentation_hud.hpp"
#include "systems/presentation/id_buffer.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/presentation_test_support.hpp"

namespace sks::game {
namespace {

using test::most_visible;
using test::play;
using test::Script;
using test::Target;

const std::filesystem::path site = test::demo_site_path();

Simulation demo() { return test::demo_presentation(); }

const BuildingDeformation& target_of(Simulation& s, ecs::Entity e) { return s.world().read<Building>(e).deformation; }

TEST(PresentationOperators, ATapSelectsAndAnUpwardStrokeStretches) {
  Simulation s = demo();
  const Target t = most_visible(s.world());
  Script script(s);
  script.tap(t.centre());
  script.line(t.centre() + glm::dvec2(0, 40), t.centre() - glm::dvec2(0, 80));
  play(s, script.done());
  EXPECT_TRUE(s.world().has<Selected>(t.entity));
  EXPECT_EQ(s.world().read_singleton<PresentationMode>()->state, PresentationState::sketch);
  EXPECT_GT(target_of(s, t.entity).stretch, 1.2) << render::presentation_hud_line(s.world());
  EXPECT_EQ(s.world().read<ShownDeformation>(t.entity).deformation, target_of(s, t.entity)) << "animated to the end";
}

TEST(PresentationOperators, SidewaysBendsCirclesTwistAndUndoTakesItBack) {
  Simulation s = demo();
  const Target t = most_visible(s.world());
  Script script(s);
  script.tap(t.centre());
  script.line(t.centre() - glm::dvec2(60, 0), t.centre() + glm::dvec2(60, 0));
  play(s, script.done());
  const BuildingDeformation bent = target_of(s, t.entity);
  EXPECT_GT(bent.bend_angle_deg, 10.0) << render::presentation_hud_line(s.world());
  Script more(s);
  more.circle(t.centre(), 50, true);
  play(s, more.done());
  EXPECT_LT(target_of(s, t.entity).twist_deg, -10.0) << "clockwise on screen is clockwise from above";
  Script undo(s);
  undo.key("Z ctrl");
  play(s, undo.done());
  EXPECT_EQ(target_of(s, t.entity), bent);
}

TEST(PresentationOperators, InflationModeInflatesFromInsideAndDeflatesFromOutside) {
  Simulation s = demo();
  const Target t = most_visible(s.world());
  const double width = t.high.x - t.low.x;
  Script script(s);
  script.tap(t.centre());
  script.key("I");
  script.line(t.centre(), t.centre() + glm::dvec2(width, 0));          // from inside out
  script.line(t.centre() + glm::dvec2(-width, 30), t.centre() + glm::dvec2(0, 30));  // from outside in
  play(s, script.done());
  const BuildingDeformation& d = target_of(s, t.entity);
  ASSERT_EQ(d.bumps.size(), 2u) << render::presentation_hud_line(s.world());
  EXPECT_GT(d.bumps[0].amount, 0.0);
  EXPECT_LT(d.bumps[1].amount, 0.0);
  EXPECT_GT(d.bumps[0].height, d.bumps[1].height) << "the second stroke was lower on the screen";
}

TEST(PresentationOperators, ARejectedStrokeChangesNothingAndSaysSo) {
  Simulation s = demo();
  const Target t = most_visible(s.world());
  Script script(s);
  script.tap(t.centre());
  script.stroke({t.centre(), t.centre() + glm::dvec2(40, 5), t.centre() + glm::dvec2(0, 10), t.centre() + glm::dvec2(40, 15),
                 t.centre() + glm::dvec2(0, 20), t.centre() + glm::dvec2(40, 25), t.centre() + glm::dvec2(0, 30)});
  const BuildingDeformation before = target_of(s, t.entity);
  play(s, script.done());
  EXPECT_EQ(target_of(s, t.entity), before);
  EXPECT_NE(render::presentation_hud_line(s.world()).find("not a gesture"), std::string::npos) << render::presentation_hud_line(s.world());
}

TEST(PresentationOperators, AChevronWalksToTheNextViewpoint) {
  Simulation s = demo();
  Script script(s);
  script.stroke({{600, 300}, {640, 330}, {680, 360}, {640, 390}, {600, 420}});
  script.wait(static_cast<int>(systems::camera_move_ticks));
  play(s, script.done());
  EXPECT_EQ(s.world().read_singleton<PresentationCamera>()->viewpoint, 1u) << render::presentation_hud_line(s.world());
}

TEST(PresentationOperators, LStartsTheAutomaticLayoutWhichSettlesAndHandsBack) {
  Simulation s = demo();
  Script script(s);
  script.key("L");
  play(s, script.text + "at " + std::to_string(script.tick + 1) + " end\n");
  EXPECT_EQ(s.world().read_singleton<PresentationMode>()->state, PresentationState::automatic_layout);
  Script later(s);
  later.wait(900);
  play(s, later.done());
  EXPECT_EQ(s.world().read_singleton<PresentationMode>()->state, PresentationState::viewing) << render::presentation_hud_line(s.world());
  EXPECT_NE(s.world().read_singleton<PresentationMode>()->feedback.find("settled"), std::string::npos)
      << "the state machine says so (the HUD showed it for a few seconds)";
}

TEST(PresentationOperators, TheHudNamesTheViewpointAndAResultGoesAtTheNextStrokeOrAfterAFewSeconds) {
  Simulation s = demo();
  Script script(s);
  script.key("escape");
  play(s, script.text + "at " + std::to_string(script.tick + 1) + " end\n");
  const std::string shown = render::presentation_hud_line(s.world());
  EXPECT_NE(shown.find("| at entrance"), std::string::npos) << shown;
  EXPECT_NE(shown.find("nothing selected"), std::string::npos) << shown;

  Script later(s);
  later.wait(static_cast<int>(render::feedback_shown_ticks));
  play(s, later.done());
  EXPECT_EQ(render::presentation_hud_line(s.world()).find("nothing selected"), std::string::npos) << "gone after a few seconds";

  Script again(s);
  again.key("escape");
  std::string text = again.text + "at " + std::to_string(again.tick + 2) + " pen down 300 300\nat " + std::to_string(again.tick + 3) +
                     " pen move 320 300\nat " + std::to_string(again.tick + 4) + " end\n";
  play(s, text);
  EXPECT_EQ(render::presentation_hud_line(s.world()).find("nothing selected"), std::string::npos) << "gone when a stroke starts";
}

TEST(PresentationOperators, AWholePresentationVerifiesBitForBit) {
  test::TempDir dir;
  const std::filesystem::path journal_path = dir / "talk.ssrec";
  Simulation s = demo();
  const Target t = most_visible(s.world());
  Script script(s);
  script.tap(t.centre());
  script.line(t.centre() + glm::dvec2(0, 40), t.centre() - glm::dvec2(0, 80));
  script.circle(t.centre(), 50, false);
  script.key("right");
  script.wait(100);
  test::record_presentation(s, site, script.done(), journal_path);
  test::expect_verifies(journal_path);
}

}  // namespace
}  // namespace sks::game

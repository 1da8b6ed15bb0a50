#include "game/presentation/presentation_session.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/gesture.hpp"
#include "components/presentation_camera.hpp"
#include "components/shown_deformation.hpp"
#include "components/presentation_mode.hpp"
#include "components/site_clock.hpp"
#include "components/sun.hpp"
#include "components/stroke.hpp"
#include "components/viewpoint.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/input/script.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/journal/journal_writer.hpp"
#include "engine/sim/track_player.hpp"
#include "engine/sim/verify.hpp"
#include "game/draw/drawing_session.hpp"
#include "game/session_input.hpp"
#include "systems/camera/camera_system.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/presentation_test_support.hpp"

namespace sks::game {
namespace {

const std::filesystem::path site = std::filesystem::path(SKETCHSTAGE_SOURCE_DIR) / "assets/scenes/demo_site.gltf";

Simulation demo(const std::string& gestures = "") { return make_presentation_simulation(0, load_presentation_scene(site), gestures); }

void play(Simulation& simulation, const std::string& script) {
  const input::InputTrack track = input::parse_script(script, "test.txt", tick_rate);
  TrackPlayer player(simulation, track);
  while (!player.finished()) player.step();
}

TEST(PresentationSession, TheSiteIsShownAsTheFileLeftItFromTheFirstViewpoint) {
  Simulation s = demo();
  ecs::World& world = s.world();
  std::size_t buildings = 0;
  world.view<const Building>().each([&](ecs::Entity e, const Building&) {
    ++buildings;
    EXPECT_FALSE(world.has<DeformedMesh>(e)) << "drawn as the shape it shares, not a copy of its own";
    EXPECT_TRUE(world.has<ShownDeformation>(e));
  });
  EXPECT_EQ(buildings, 16u);
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  ASSERT_NE(camera, nullptr);
  EXPECT_EQ(camera->viewpoint, 0u);
  EXPECT_FALSE(camera->moving());
}

TEST(PresentationSession, TheRightArrowWalksToTheNextViewpoint) {
  Simulation s = demo();
  play(s, "at 5 key right\nat " + std::to_string(6 + systems::camera_move_ticks) + " end\n");
  const PresentationCamera& camera = *s.world().read_singleton<PresentationCamera>();
  EXPECT_EQ(camera.viewpoint, 1u);
  EXPECT_FALSE(camera.moving());
  s.world().view<const Viewpoint>().each([&](const Viewpoint& v) {
    if (v.order == 1) {
      EXPECT_EQ(camera.position, v.position);
    }
  });
}

TEST(PresentationSession, AFinishedStrokeIsRecognisedWithTheShippedSet) {
  Simulation s = demo(test::shipped_gestures());
  std::string up;
  for (int i = 0; i <= 12; ++i) up += "at " + std::to_string(10 + i) + " pen " + (i ? "move" : "down") + " 640 " + std::to_string(500 - 20 * i) + "\n";
  play(s, up + "at 23 pen up 640 260\nat 30 end\n");
  const PresentationMode& mode = *s.world().read_singleton<PresentationMode>();
  EXPECT_EQ(mode.last_gesture, "up");
  EXPECT_TRUE(mode.last_accepted);
  EXPECT_EQ(mode.feedback, "up: select a building first (tap it or draw a loop around it)");
  EXPECT_EQ(s.world().find_pool<Stroke>()->size(), 0u) << "a taken stroke is gone";
}

TEST(PresentationSession, ARecordedPresentationVerifiesAndNamesAChangedScene) {
  test::TempDir dir;
  const std::filesystem::path copy = dir / "site.gltf";
  std::filesystem::copy_file(site, copy);
  std::filesystem::copy_file(site.parent_path() / "demo_site.bin", dir / "demo_site.bin");
  const std::filesystem::path journal_path = dir / "talk.ssrec";
  {
    Simulation s = make_presentation_simulation(0, load_presentation_scene(copy), test::shipped_gestures());
    test::record_presentation(s, copy, "at 3 key right\nat 40 key left\nat 60 end\n", journal_path);
  }
  const SessionInput input = load_session_input(journal_path.string());
  Simulation replay = make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, replay);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_EQ(report.ticks_verified, 61u);

  write_file_atomically(copy, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>("{}"), 2));
  try {
    make_session_simulation(input);
    FAIL() << "a changed scene replays";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has changed since it was recorded"), std::string::npos) << e.what();
  }
}

// A site that says where it stands and when to study it: the presentation opens with the sun
// where it is then, T moves it on an hour, and the session replays bit for bit.
TEST(PresentationSession, ASitesTimeOfDayPlacesTheSunAndTMovesItInAReplayableSession) {
  test::TempDir dir;
  const std::vector<std::uint8_t> bytes = read_whole_file(site);
  nlohmann::json doc = nlohmann::json::parse(bytes.begin(), bytes.end());
  doc["scenes"][0]["extras"]["sketchstage"]["site"] = {{"latitude", 48.85}, {"longitude", 2.35}, {"utc_offset_hours", 2},
                                                       {"time", "2026-06-21T09:00"}};
  const std::filesystem::path copy = dir / "site.gltf";
  const std::string text = doc.dump();
  write_file_atomically(copy, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  std::filesystem::copy_file(site.parent_path() / "demo_site.bin", dir / "demo_site.bin");
  const PresentationScene scene = load_presentation_scene(copy);
  const glm::vec3 file_light = scene.sun.direction;
  const std::filesystem::path journal_path = dir / "study.ssrec";
  {
    Simulation s = make_presentation_simulation(0, scene, test::shipped_gestures());
    const glm::vec3 at_nine = s.world().read_singleton<Sun>()->direction;
    EXPECT_NE(at_nine, file_light) << "the site's time, not the file's light";
    EXPECT_LT(at_nine.x, -0.8f) << "a morning sun in the east shines west";
    test::record_presentation(s, copy, "at 3 key T\nat 4 key T\nat 20 end\n", journal_path);
    EXPECT_EQ(s.world().read_singleton<SiteClock>()->hour, 11);
    EXPECT_EQ(s.world().read_singleton<PresentationMode>()->feedback.rfind("sun 2026-06-21T11:00", 0), 0u);
  }
  const SessionInput input = load_session_input(journal_path.string());
  Simulation replay = make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, replay);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_EQ(replay.world().read_singleton<SiteClock>()->hour, 11);
}

}  // namespace
}  // namespace sks::game

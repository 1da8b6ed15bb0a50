// The live presentation end to end: `sketchstage present` in a real window (Xvfb under ctest),
// driven by real X pointer and key events from xdotool. A tap selects condominium_5 and an upward
// drag stretches it, Right walks to the next viewpoint, Ctrl+S saves the presented scene, and the
// journal verifies; --viewpoint starts the recorded presentation elsewhere; a presentation killed
// mid-talk (SIGKILL) is recovered from its journal, headless and in the window, and goes on; design
// mode raises a building there that Ctrl+S saves.

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "components/presentation_camera.hpp"
#include "engine/journal/journal_reader.hpp"
#include "engine/sim/verify.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/session_input.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/game/live_window_support.hpp"

namespace sks::game {
namespace {

using test::run;
using test::skip_without_display;
using test::wait_exit;
using test::wait_for;

const std::string site = std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scenes/demo_site.gltf";

pid_t start_present(const std::string& data_home, std::vector<std::string> args) {
  args.insert(args.begin(), "present");
  return test::start_sketchstage(SKETCHSTAGE_BINARY, args, data_home);
}

bool window_shows() { return wait_for("xdotool search --onlyvisible --name 'sketchstage present' > /dev/null 2>&1", 15); }

// The journal verifies tick by tick; its replay's World is returned.
Simulation verified(const std::string& journal) {
  const SessionInput input = load_session_input(journal);
  EXPECT_TRUE(input.journal.has_value());
  EXPECT_EQ(input.journal->header.mode, "presentation");
  Simulation replay = make_session_simulation(input);
  const VerifyReport report = verify_journal(*input.journal, replay);
  EXPECT_FALSE(report.divergence.has_value()) << describe(*report.divergence);
  EXPECT_EQ(report.ticks_verified, input.journal->tick_count());
  return replay;
}

double stretch_of(const std::string& scene_path, const std::string& building) {
  for (const SceneBuilding& b : load_presentation_scene(scene_path).buildings)
    if (b.building.name == building) return b.building.deformation.stretch;
  ADD_FAILURE() << building << " is not in " << scene_path;
  return 0.0;
}

// Events of that kind in the journal; every event without one.
std::size_t count_events(const journal::JournalContents& journal, std::optional<input::EventKind> kind = {}) {
  std::size_t n = 0;
  for (const journal::Chunk& chunk : journal.chunks)
    for (const input::InputEvent& e : chunk.events) n += !kind || e.kind == *kind ? 1 : 0;
  return n;
}

// Taps condominium_5 from the entrance viewpoint (where the shipped walkthrough script has it) and
// drags up over it.
void stretch_condominium_5() {
  ASSERT_TRUE(run("sleep 0.3 && xdotool mousemove --sync 738 320 && xdotool mousedown 1 && sleep 0.05 && xdotool mouseup 1"));
  ASSERT_TRUE(run("sleep 0.3"));
  ASSERT_TRUE(test::drag_vertically(738, 430, 250, 12, 0.03));
}

TEST(PresentWindow, ATapAndAnUpwardDragStretchRightWalksOnAndCtrlSSaves) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  test::TempDir dir;
  const std::string journal = (dir / "talk.ssrec").string();
  const std::string saved = (dir / "presented.gltf").string();
  // The scene's buffer is found beside the saved copy only in the scene's folder: save there.
  const std::string copy = (dir / "demo_site.gltf").string();
  ASSERT_TRUE(run("cp " + site + " " + std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scenes/demo_site.bin " + dir.path().string()));
  const pid_t pid = start_present(dir.path().string(), {copy, "--record", journal, "--save", saved});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(window_shows()) << "the presentation window did not appear";
  stretch_condominium_5();
  ASSERT_TRUE(run("sleep 0.5 && xdotool key ctrl+s && sleep 0.3 && xdotool key Right && sleep 2"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(wait_exit(pid), 0) << "present did not end cleanly";

  EXPECT_GT(stretch_of(saved, "condominium_5"), 1.1) << "condominium_5 in the saved scene";
  Simulation replay = verified(journal);
  EXPECT_EQ(replay.world().read_singleton<PresentationCamera>()->viewpoint, 1u) << "Right walked to the next viewpoint";
}

TEST(PresentWindow, TheStartingViewpointIsRecordedSoTheReplayStartsThereToo) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  test::TempDir dir;
  const std::string journal = (dir / "talk.ssrec").string();
  const pid_t pid = start_present(dir.path().string(), {site, "--viewpoint", "2", "--record", journal});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(window_shows());
  ASSERT_TRUE(run("sleep 0.5"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(wait_exit(pid), 0);
  Simulation replay = verified(journal);
  EXPECT_EQ(replay.world().read_singleton<PresentationCamera>()->viewpoint, 2u);
  EXPECT_FALSE(std::filesystem::exists(dir / "talk-unsaved.gltf")) << "nothing was changed, so nothing is kept";
}

TEST(PresentWindow, ClosingWithChangesSinceTheLastSaveKeepsThemBesideTheJournal) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  test::TempDir dir;
  const std::string journal = (dir / "talk.ssrec").string();
  const pid_t pid = start_present(dir.path().string(), {site, "--record", journal, "--save", (dir / "presented.gltf").string()});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(window_shows());
  stretch_condominium_5();
  ASSERT_TRUE(run("sleep 1"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(wait_exit(pid), 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "presented.gltf")) << "never saved";
  const std::string kept = (dir / "talk-unsaved.gltf").string();
  ASSERT_TRUE(std::filesystem::exists(kept)) << "the stretch is not lost";
  EXPECT_GT(stretch_of(kept, "condominium_5"), 1.1);
}

TEST(PresentWindow, AKilledPresentationIsRecoveredFromItsJournalAndGoesOn) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  test::TempDir dir;
  ASSERT_TRUE(run("cp " + site + " " + std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scenes/demo_site.bin " + dir.path().string()));
  const std::string scene = (dir / "demo_site.gltf").string();
  const std::string journal_path = (dir / "talk.ssrec").string();
  const pid_t pid = start_present(dir.path().string(), {scene, "--record", journal_path});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(window_shows());
  const auto shown = std::chrono::steady_clock::now();
  stretch_condominium_5();
  ASSERT_TRUE(run("sleep 1.5"));
  const double ran_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - shown).count();
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  ASSERT_EQ(wait_exit(pid), 128 + SIGKILL);

  // Everything up to the last flush is there: the whole stroke (a pen-up flushes) and the ticks after.
  const journal::JournalContents journal = journal::load_journal(journal_path);
  EXPECT_EQ(count_events(journal, input::EventKind::mouse_down), 2u) << "the tap and the drag";
  EXPECT_EQ(count_events(journal, input::EventKind::mouse_up), 2u);
  const std::uint32_t ticks = journal.tick_count();
  std::printf("recovered %u ticks and %zu events of a presentation killed after about %.0f ticks in the window\n", ticks,
              count_events(journal), ran_seconds * 60.0);
  // A pen-up flushes its chunk: the tick of the drag's release is in the intact part, whatever the
  // load (a loaded machine runs fewer ticks than the wall clock says, so lost ticks are printed, not
  // bounded, here; the writer's tests bound a chunk to 60 ticks).
  std::uint32_t last_release = 0;
  for (const journal::Chunk& chunk : journal.chunks)
    for (const input::InputEvent& e : chunk.events)
      if (e.kind == input::EventKind::mouse_up) last_release = e.tick;
  EXPECT_GT(ticks, last_release);

  // Restored headless, the presented state is the one the presenter had.
  const std::string saved = (dir / "recovered.gltf").string();
  ASSERT_TRUE(run(std::string(SKETCHSTAGE_BINARY) + " present --recover " + journal_path + " --headless --save " + saved + " > /dev/null 2>&1"));
  EXPECT_GT(stretch_of(saved, "condominium_5"), 1.1);

  // Recovered in the window, the presentation goes on in a copy of the journal that verifies whole.
  const pid_t again = start_present(dir.path().string(), {"--recover", journal_path});
  ASSERT_TRUE(window_shows());
  ASSERT_TRUE(run("sleep 0.3 && xdotool key Right && sleep 2"));
  ASSERT_EQ(::kill(again, SIGINT), 0);
  ASSERT_EQ(wait_exit(again), 0);
  const std::string continued = (dir / "talk-recovered.ssrec").string();
  Simulation replay = verified(continued);
  EXPECT_GT(replay.next_tick(), ticks);
  EXPECT_EQ(replay.world().read_singleton<PresentationCamera>()->viewpoint, 1u) << "the key pressed after recovery";
  EXPECT_EQ(journal::load_journal(journal_path).tick_count(), ticks) << "the original journal is left as it was";
}

// Design mode in the window (issue 20): B, a touch on the ground, a drag from inside that grows a
// wing, B raises it, Ctrl+S saves a site of 17 buildings; the journal verifies. At full speed and
// with every frame 60 ms late (a slow, busy machine: every due tick still runs).
void design_in_the_window(std::uint32_t frame_delay_ms) {
  test::TempDir dir;
  const std::string journal = (dir / "talk.ssrec").string();
  const std::string saved = (dir / "designed.gltf").string();
  ASSERT_TRUE(run("cp " + site + " " + std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scenes/demo_site.bin " + dir.path().string()));
  std::vector<std::string> args = {(dir / "demo_site.gltf").string(), "--record", journal, "--save", saved};
  if (frame_delay_ms > 0) args.insert(args.end(), {"--frame-delay-ms", std::to_string(frame_delay_ms)});
  const pid_t pid = start_present(dir.path().string(), args);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(window_shows());
  ASSERT_TRUE(run("sleep 0.5 && xdotool key b && sleep 2.5"));  // the camera's move to the top view: 1.5 s
  ASSERT_TRUE(run("xdotool mousemove --sync 640 360 && xdotool mousedown 1 && sleep 0.05 && xdotool mouseup 1 && sleep 0.3"));
  ASSERT_TRUE(test::drag_vertically(650, 360, 190, 14, 0.03));
  ASSERT_TRUE(run("sleep 0.5 && xdotool key b && sleep 2.5 && xdotool key ctrl+s && sleep 1"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(wait_exit(pid), 0);
  ASSERT_TRUE(std::filesystem::exists(saved)) << "Ctrl+S saved nothing";
  const PresentationScene designed = load_presentation_scene(saved);
  EXPECT_EQ(designed.buildings.size(), 17u);
  bool found = false;
  for (const SceneBuilding& b : designed.buildings) found = found || (b.building.name == "designed 1" && b.drawn.has_value());
  EXPECT_TRUE(found) << "the designed building, with its footprint";
  verified(journal);
}

TEST(PresentWindow, DesignModeRaisesABuildingThatCtrlSSaves) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  design_in_the_window(0);
}

TEST(PresentWindow, DesignModeHoldsUpWhenEveryFrameIsLate) {
  if (skip_without_display()) GTEST_SKIP() << "needs DISPLAY and xdotool: run through ctest, which starts Xvfb";
  design_in_the_window(60);
}

TEST(PresentWindow, AViewpointTheSceneLacksIsRefusedBeforeAnyWindowOrJournal) {
  test::TempDir dir;
  const std::string journal = (dir / "talk.ssrec").string();
  const std::string err = (dir / "err.txt").string();
  EXPECT_FALSE(run(std::string(SKETCHSTAGE_BINARY) + " present " + site + " --viewpoint 9 --record " + journal + " 2> " + err));
  EXPECT_TRUE(run("grep -q 'demo_site.gltf: --viewpoint 9: the scene has 4 viewpoints' " + err));
  EXPECT_FALSE(std::filesystem::exists(journal));
}

}  // namespace
}  // namespace sks::game

// The live presentation end to end: `sketchstage present` in a real window (Xvfb under ctest),
// driven by real X pointer and key events from xdotool. A tap selects condominium_5 and an upward
// drag stretches it, Right walks to the next viewpoint, Ctrl+S saves the presented scene, and the
// journal verifies; --viewpoint starts the recorded presentation elsewhere.

#include <csignal>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "components/presentation_camera.hpp"
#include "engine/sim/verify.hpp"
#include "game/scene/presentation_scene.hpp"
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
  // condominium_5 from the entrance viewpoint (as the shipped walkthrough script has it).
  ASSERT_TRUE(run("sleep 0.3 && xdotool mousemove --sync 738 320 && xdotool mousedown 1 && sleep 0.05 && xdotool mouseup 1"));
  ASSERT_TRUE(run("sleep 0.3 && xdotool mousemove --sync 738 430 && sleep 0.05 && xdotool mousedown 1"));
  for (int i = 1; i <= 12; ++i) ASSERT_TRUE(run("sleep 0.02 && xdotool mousemove --sync 738 " + std::to_string(430 - 15 * i)));
  ASSERT_TRUE(run("sleep 0.05 && xdotool mouseup 1 && sleep 0.5 && xdotool key ctrl+s && sleep 0.3 && xdotool key Right && sleep 2"));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  ASSERT_EQ(wait_exit(pid), 0) << "present did not end cleanly";

  const PresentationScene scene = load_presentation_scene(saved);
  double stretch = 1.0;
  for (const SceneBuilding& b : scene.buildings)
    if (b.building.name == "condominium_5") stretch = b.building.deformation.stretch;
  EXPECT_GT(stretch, 1.1) << "condominium_5 in the saved scene";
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

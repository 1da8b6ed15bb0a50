#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "components/contour.hpp"
#include "components/pointer.hpp"
#include "components/skeleton.hpp"
#include "engine/input/quantize.hpp"
#include "engine/input/script.hpp"
#include "engine/sim/track_player.hpp"
#include "game/session_input.hpp"
#include "game/studio/studio_session.hpp"
#include "systems/contour/curvature_word.hpp"
#include "tests/support/hid_corpus.hpp"
#include "tests/support/track_hashes.hpp"

namespace sks::game {
namespace {

std::vector<std::uint64_t> run(const std::string& script, Simulation& sim) {
  return test::play_and_hash(sim, input::parse_script(script, "studio test"));
}

float top_of(const Contour& c) {
  float top = 1e9f;
  for (const ContourLoop& loop : c.loops)
    for (const glm::vec2& p : loop.points) top = std::min(top, p.y);
  return top;
}

std::string upward_stroke(float start_y) {
  std::string s;
  int tick = 1;
  s += "at " + std::to_string(tick++) + " pen down 640 " + std::to_string(start_y) + " pressure 0.8\n";
  for (float y = start_y - 5.0f; y > 120.0f; y -= 5.0f) s += "at " + std::to_string(tick++) + " pen move 640 " + std::to_string(y) + "\n";
  s += "at " + std::to_string(tick) + " pen up 640 120\n";
  return s;
}

TEST(StudioSession, ANewDocumentIsTheInitialOval) {
  Simulation sim = make_studio_simulation();
  run("at 0 pen hover 10 10\n", sim);
  const Contour* c = sim.world().read_singleton<Contour>();
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->loops.size(), 1u);
  EXPECT_NEAR(top_of(*c), 270.0f, 1.0f);
}

TEST(StudioSession, AStrokeFromInsideGrowsAProtrusionAlongIt) {
  Simulation sim = make_studio_simulation();
  run(upward_stroke(330.0f), sim);
  const Contour* c = sim.world().read_singleton<Contour>();
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->loops.size(), 1u) << "the protrusion is part of the shape";
  EXPECT_LT(top_of(*c), 140.0f) << "the contour reaches up along the stroke";
  const Skeleton* s = sim.world().read_singleton<Skeleton>();
  EXPECT_GT(s->edges.size(), 1u);
  EXPECT_EQ(s->edges.back().rank, 0) << "started nearer the skeleton than the contour: main structure";
}

TEST(StudioSession, AStrokeStartedNearTheContourAddsADetail) {
  Simulation sim = make_studio_simulation();
  run(upward_stroke(290.0f), sim);  // 20 px in: past the posturing band (13.5 px), nearer the contour than the skeleton
  EXPECT_EQ(sim.world().read_singleton<Skeleton>()->edges.back().rank, -1);
}

TEST(StudioSession, AStrokeFromOutsideCarvesInsteadOfGrowing) {
  Simulation sim = make_studio_simulation();
  run(upward_stroke(600.0f), sim);
  const Skeleton& s = *sim.world().read_singleton<Skeleton>();
  ASSERT_GT(s.edges.size(), 1u);
  EXPECT_FALSE(s.edges[0].carves) << "the oval stays";
  for (std::size_t i = 1; i < s.edges.size(); ++i) EXPECT_TRUE(s.edges[i].carves) << "a cut, not a branch: edge " << i;
  EXPECT_EQ(sim.world().read_singleton<Contour>()->loops.size(), 2u) << "from below the oval to above it: cut in two";
}

TEST(StudioSession, AShortCutFromOutsideMakesANotch) {
  Simulation sim = make_studio_simulation();
  // From 20 px above the oval's top (270) down to 320.
  std::string s = "at 1 pen down 640 250 pressure 0.8\n";
  for (int i = 1; i <= 14; ++i) s += "at " + std::to_string(1 + i) + " pen move 640 " + std::to_string(250 + 5 * i) + "\n";
  run(s + "at 16 pen up 640 320\n", sim);
  const Contour& c = *sim.world().read_singleton<Contour>();
  ASSERT_EQ(c.loops.size(), 1u) << "a notch, not a split";
  EXPECT_FALSE(c.loops[0].hole);
  // Straight down from the cut's start the contour is now well below the old top.
  float top_under_cut = 1e9f;
  for (const glm::vec2 p : c.loops[0].points)
    if (std::abs(p.x - 640.0f) < 2.0f) top_under_cut = std::min(top_under_cut, p.y);
  EXPECT_GT(top_under_cut, 290.0f);
  EXPECT_NEAR(top_of(c), 270.0f, 3.0f) << "beside the notch the top is where it was";
}

TEST(StudioSession, AScriptedSessionReplaysWithTheSameHashes) {
  const std::string script = std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scripts/studio_animal.txt";
  const input::InputTrack track = input::load_script(script);
  auto hashes = [&] {
    Simulation sim = make_studio_simulation();
    TrackPlayer player(sim, track);
    std::vector<std::uint64_t> out;
    while (!player.finished()) {
      player.step();
      out.push_back(sim.world().state_hash().combined);
      EXPECT_EQ(out.back(), sim.world().state_hash(ecs::HashMode::full).combined);
    }
    return out;
  };
  const auto first = hashes();
  EXPECT_EQ(first, hashes());
  EXPECT_EQ(first.size(), track.tick_count);
}


TEST(StudioSession, AStrokeThatStartsOnTheContourIsNotStructuring) {
  Simulation sim = make_studio_simulation();
  run(upward_stroke(272.0f), sim);  // 2 px inside the top: within the snapping distance
  EXPECT_EQ(sim.world().read_singleton<Skeleton>()->edges.size(), 1u);
}


TEST(StudioSession, CtrlZUndoesAWholeStrokeAndCtrlShiftZRedoesIt) {
  Simulation sim = make_studio_simulation();
  const std::string stroke = upward_stroke(330.0f);  // ends at tick 43
  run(stroke, sim);
  const float grown_top = top_of(*sim.world().read_singleton<Contour>());
  const std::size_t grown_edges = sim.world().read_singleton<Skeleton>()->edges.size();
  ASSERT_LT(grown_top, 140.0f);
  run("at 50 key Z ctrl\n", sim);
  EXPECT_EQ(sim.world().read_singleton<Skeleton>()->edges.size(), 1u) << "back to the oval";
  EXPECT_NEAR(top_of(*sim.world().read_singleton<Contour>()), 270.0f, 1.0f);
  run("at 51 key Z ctrl\n", sim);
  EXPECT_EQ(sim.world().read_singleton<Skeleton>()->edges.size(), 1u) << "nothing more to undo";
  run("at 52 key Z ctrl shift\n", sim);
  EXPECT_EQ(sim.world().read_singleton<Skeleton>()->edges.size(), grown_edges);
  EXPECT_FLOAT_EQ(top_of(*sim.world().read_singleton<Contour>()), grown_top) << "the same shape comes back";
}


// The convex maxima (M+) of the final contour's codon word: one at the tip of every part grown.
int protrusion_tips(const std::string& script_name) {
  const std::string script = std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scripts/" + script_name;
  Simulation sim = make_studio_simulation();
  test::play_and_hash(sim, input::load_script(script));
  const Contour& contour = *sim.world().read_singleton<Contour>();
  EXPECT_EQ(contour.loops.size(), 1u) << script_name << ": one outline, no stray parts or holes";
  float heaviest = 0.0f;
  for (const SkeletonNode& n : sim.world().read_singleton<Skeleton>()->nodes) heaviest = std::max(heaviest, n.weight);
  const std::string word = contour::curvature_word(contour.loops.front(), contour::codon_threshold(heaviest));
  int tips = 0;
  for (std::size_t at = word.find("M+"); at != std::string::npos; at = word.find("M+", at + 1)) ++tips;
  return tips;
}

TEST(StudioSession, TheShippedCarvingSplitsOffTheOvalsEnd) {
  Simulation sim = make_studio_simulation();
  test::play_and_hash(sim, input::load_script(std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scripts/studio_carved.txt"));
  const Contour& c = *sim.world().read_singleton<Contour>();
  ASSERT_EQ(c.loops.size(), 2u);
  EXPECT_FALSE(c.loops[0].hole);
  EXPECT_FALSE(c.loops[1].hole);
}

TEST(StudioSession, TheShippedPicturesGrowEveryPartTheirStrokesDraw) {
  EXPECT_GE(protrusion_tips("studio_animal.txt"), 7) << "four legs, a tail and two ears";
  EXPECT_GE(protrusion_tips("studio_hand.txt"), 6) << "four fingers, a thumb and the wrist";
}

// One stroke of a capture as the studio's World saw it, tick by tick.
struct StudioStroke {
  std::vector<float> pressures;   // the PointerState's at the end of each tick the tip was down
  std::size_t pen_ticks = 0;      // ticks that took pen events
  std::size_t stale_ticks = 0;    // of those, ticks after which the World did not hold the last one
  bool shape_changed = false;     // the contour at the stroke's end differs from the one before it
};

bool same_shape(const Contour& a, const Contour& b) {
  if (a.loops.size() != b.loops.size()) return false;
  for (std::size_t i = 0; i < a.loops.size(); ++i)
    if (a.loops[i].points != b.loops[i].points || a.loops[i].hole != b.loops[i].hole) return false;
  return true;
}

// Plays `track` until its first stroke is lifted. A sample must reach the World in the tick that
// takes it (the one its capture time falls in), not later: a live pen would lag otherwise.
StudioStroke play_first_stroke(Simulation& sim, const input::InputTrack& track) {
  StudioStroke out;
  TrackPlayer player(sim, track);
  std::size_t next = 0;
  std::optional<Contour> before;
  bool down = false, lifted = false;
  while (!player.finished() && !lifted) {
    if (const Contour* c = sim.world().read_singleton<Contour>(); c != nullptr && !down) before = *c;
    const std::uint32_t tick = player.step();
    const input::InputEvent* last_pen = nullptr;
    for (; next < track.events.size() && track.events[next].tick == tick; ++next) {
      const input::InputEvent& e = track.events[next];
      if (!input::is_pen(e.kind)) continue;
      last_pen = &e;
      down = down || e.kind == input::EventKind::pen_down;
      lifted = lifted || (down && e.kind == input::EventKind::pen_up);
    }
    const PointerState* pointer = sim.world().read_singleton<PointerState>();
    if (last_pen != nullptr) {
      ++out.pen_ticks;
      if (pointer == nullptr || pointer->time_us != last_pen->time_us || pointer->pressure != input::pressure_unit(last_pen->pressure))
        ++out.stale_ticks;
    }
    if (down && pointer != nullptr && pointer->tip_down) out.pressures.push_back(pointer->pressure);
  }
  const Contour* after = sim.world().read_singleton<Contour>();
  out.shape_changed = before && after != nullptr && !same_shape(*before, *after);
  return out;
}

// The studio acceptance test: a real recorded stroke, decoded and mapped as `record --hid`
// maps it, drives the contour studio, not only the drawing session. The studio keeps no Stroke
// component (its strokes become skeleton branches), so the samples are read from the pointer.
TEST(StudioSession, ARealPenCaptureStrokeActsOnTheShapeWithItsPressure) {
  const std::filesystem::path path = test::hid_corpus_dir() / "uclogic_v2_Huion_HS610_if0.hid";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no HID capture at " << path.string();
  Simulation sim = make_studio_simulation();
  const StudioStroke stroke = play_first_stroke(sim, load_capture_input(path.string()).track);
  EXPECT_GT(stroke.pen_ticks, 10u);
  EXPECT_EQ(stroke.stale_ticks, 0u) << "each tick's last pen sample is in the World after that tick";
  ASSERT_GT(stroke.pressures.size(), 10u);
  const auto [lightest, heaviest] = std::minmax_element(stroke.pressures.begin(), stroke.pressures.end());
  EXPECT_GT(*heaviest - *lightest, 0.1f) << "pressure varies along the stroke";
  // The HS610's first stroke starts inside the oval: it grows a part.
  EXPECT_TRUE(stroke.shape_changed);
  EXPECT_GT(sim.world().read_singleton<Skeleton>()->edges.size(), 1u);
}

}  // namespace
}  // namespace sks::game

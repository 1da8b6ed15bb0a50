// Posturing strokes on scripted studio sessions: the operator as a user meets it.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "components/contour.hpp"
#include "components/posturing_gesture.hpp"
#include "components/skeleton.hpp"
#include "engine/input/script.hpp"
#include "game/studio/studio_session.hpp"
#include "tests/support/track_hashes.hpp"

namespace sks::game {
namespace {

std::vector<std::uint64_t> run(const std::string& script, Simulation& sim) {
  return test::play_and_hash(sim, input::parse_script(script, "posturing test"));
}

std::string at(int tick, const std::string& what) { return "at " + std::to_string(tick) + " " + what + "\n"; }
std::string xy(glm::vec2 p) { return std::to_string(p.x) + " " + std::to_string(p.y); }

// A protrusion straight up from (640, 330) (thick) or from (640, 290), near the top (thin).
std::string grow_up(float from_y) {
  std::string s = at(1, "pen down 640 " + std::to_string(from_y) + " pressure 0.8");
  int tick = 2;
  for (float y = from_y - 5.0f; y >= 150.0f; y -= 5.0f) s += at(tick++, "pen move 640 " + std::to_string(y));
  return s + at(tick, "pen up 640 150");
}

// A drag from `from` by `by` in 20 steps, from tick `start`; returns the script, the release at start + 21.
std::string drag(int start, glm::vec2 from, glm::vec2 by, bool release = true) {
  std::string s = at(start, "pen down " + xy(from) + " pressure 0.8");
  for (int i = 1; i <= 20; ++i) s += at(start + i, "pen move " + xy(from + by * (static_cast<float>(i) / 20.0f)));
  if (release) s += at(start + 21, "pen up " + xy(from + by));
  return s;
}

glm::vec2 top_point(const Contour& c) {
  glm::vec2 top{0, 1e9f};
  for (const ContourLoop& loop : c.loops)
    for (const glm::vec2 p : loop.points)
      if (p.y < top.y) top = p;
  return top;
}

float distance_to(const Contour& c, glm::vec2 p) {
  float best = 1e9f;
  for (const ContourLoop& loop : c.loops)
    for (const glm::vec2 q : loop.points) best = std::min(best, glm::distance(p, q));
  return best;
}

TEST(StudioPosturing, DraggingAProtrusionsTipSidewaysBendsItAboutItsTail) {
  Simulation sim = make_studio_simulation();
  run(grow_up(330.0f), sim);
  const Skeleton before = *sim.world().read_singleton<Skeleton>();
  const Contour contour_before = *sim.world().read_singleton<Contour>();
  const glm::vec2 tip = top_point(contour_before) + glm::vec2(0, 1);
  run(drag(60, tip, {120, 0}), sim);
  const Skeleton& after = *sim.world().read_singleton<Skeleton>();
  ASSERT_EQ(after.nodes.size(), before.nodes.size());
  EXPECT_GT(after.nodes.back().position.x, before.nodes.back().position.x + 20.0f) << "the tip moved right";
  EXPECT_EQ(after.nodes[2].position, before.nodes[2].position) << "the tail, where the protrusion meets the oval, does not move";
  EXPECT_EQ(after.nodes[0].position, before.nodes[0].position);
  EXPECT_EQ(after.nodes[1].position, before.nodes[1].position);
  // Away from the protrusion the contour is as it was: the lower half of the oval.
  const Contour& contour_after = *sim.world().read_singleton<Contour>();
  int compared = 0;
  for (const glm::vec2 p : contour_before.loops[0].points)
    if (p.y > 380.0f) {
      EXPECT_LT(distance_to(contour_after, p), 0.5f) << p.x << "," << p.y;
      ++compared;
    }
  EXPECT_GT(compared, 100);
}

TEST(StudioPosturing, TheDragIsAGhostUntilThePenLiftsAndEscapeCancelsIt) {
  Simulation sim = make_studio_simulation();
  run(grow_up(330.0f), sim);
  const Skeleton before = *sim.world().read_singleton<Skeleton>();
  const glm::vec2 tip = top_point(*sim.world().read_singleton<Contour>()) + glm::vec2(0, 1);
  run(drag(60, tip, {100, 0}, false), sim);
  EXPECT_TRUE(sim.world().read_singleton<PosturingGesture>()->active);
  EXPECT_EQ(sim.world().read_singleton<Skeleton>()->nodes.back().position, before.nodes.back().position)
      << "the document waits for the pen to lift";
  const GhostContour* ghost = sim.world().read_singleton<GhostContour>();
  ASSERT_NE(ghost, nullptr);
  ASSERT_FALSE(ghost->contour.loops.empty());
  EXPECT_GT(top_point(ghost->contour).x, tip.x + 10.0f) << "the ghost shows the new posture";
  run(at(81, "key escape") + at(82, "pen up " + xy(tip + glm::vec2(100, 0))), sim);
  EXPECT_FALSE(sim.world().read_singleton<PosturingGesture>()->active);
  EXPECT_TRUE(sim.world().read_singleton<GhostContour>()->contour.loops.empty());
  EXPECT_EQ(sim.world().read_singleton<Skeleton>()->nodes.back().position, before.nodes.back().position) << "cancelled";
}

TEST(StudioPosturing, CtrlZUndoesAPostureAndTheSessionReplaysBitForBit) {
  const std::string script = grow_up(330.0f) + drag(60, {640, 137}, {-90, 30}) + at(90, "key Z ctrl");
  auto play = [&] {
    Simulation sim = make_studio_simulation();
    std::vector<std::uint64_t> hashes = run(script.substr(0, script.find("at 90 key")), sim);
    const glm::vec2 posed_tip = sim.world().read_singleton<Skeleton>()->nodes.back().position;
    EXPECT_LT(posed_tip.x, 620.0f) << "dragged left";
    const std::vector<std::uint64_t> rest = run(at(90, "key Z ctrl"), sim);
    hashes.insert(hashes.end(), rest.begin(), rest.end());
    EXPECT_EQ(sim.world().read_singleton<Skeleton>()->nodes.back().position, glm::vec2(640, 150)) << "undone";
    return hashes;
  };
  EXPECT_EQ(play(), play());
}

TEST(StudioPosturing, TheSameDragMovesAWideBranchLessThanAThinOne) {
  auto tip_moved = [](float grown_from) {
    Simulation sim = make_studio_simulation();
    run(grow_up(grown_from), sim);
    const glm::vec2 before = sim.world().read_singleton<Skeleton>()->nodes.back().position;
    const glm::vec2 tip = top_point(*sim.world().read_singleton<Contour>()) + glm::vec2(0, 1);
    run(drag(60, tip, {100, 0}), sim);
    return glm::distance(sim.world().read_singleton<Skeleton>()->nodes.back().position, before);
  };
  const float thick = tip_moved(330.0f);
  const float thin = tip_moved(285.0f);
  EXPECT_GT(thin, 1.5f * thick) << "thin " << thin << ", thick " << thick;
  EXPECT_GT(thick, 5.0f) << "heavy, but it moves";
}

TEST(StudioPosturing, GrabbingTheAnimalsHeadPicksTheNecksLevelNotTheBody) {
  Simulation sim = make_studio_simulation();
  test::play_and_hash(sim, input::load_script(std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scripts/studio_animal.txt"));
  const Skeleton& s = *sim.world().read_singleton<Skeleton>();
  // The contour point under the head, below its node at about (873, 172).
  glm::vec2 grab{0, 0};
  float best = 1e9f;
  for (const glm::vec2 p : sim.world().read_singleton<Contour>()->loops[0].points)
    if (glm::distance(p, glm::vec2(885, 200)) < best) {
      best = glm::distance(p, glm::vec2(885, 200));
      grab = p;
    }
  run(at(400, "pen down " + xy(grab) + " pressure 0.8"), sim);
  const PosturingGesture& g = *sim.world().read_singleton<PosturingGesture>();
  ASSERT_TRUE(g.active);
  EXPECT_LT(g.rank, 0) << "a detail's level, not the body's rank 0";
  for (const SkeletonEdge& e : s.edges) {
    const bool in_branch = std::find(g.branch.begin(), g.branch.end(), e.a) != g.branch.end() &&
                           std::find(g.branch.begin(), g.branch.end(), e.b) != g.branch.end();
    if (in_branch) {
      EXPECT_LT(e.rank, 0) << "no body edge in the branch";
    }
  }
  EXPECT_GE(g.branch.size(), 2u);
}

TEST(StudioPosturing, TheEarsOnALoweredHeadKeepTheirPairwiseDistances) {
  const std::string folder = std::string(SKETCHSTAGE_SOURCE_DIR) + "/assets/scripts/";
  Simulation before = make_studio_simulation();
  test::play_and_hash(before, input::load_script(folder + "studio_animal.txt"));
  Simulation after = make_studio_simulation();
  test::play_and_hash(after, input::load_script(folder + "studio_animal_posed.txt"));
  const Skeleton& a = *before.world().read_singleton<Skeleton>();
  const Skeleton& b = *after.world().read_singleton<Skeleton>();
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << "posturing moves nodes, it adds none";
  // The ears: every node on and above the head (whose node is at about (896, 162)) thinner than
  // 20 px; the head's and the neck's own nodes are 26 px wide or more.
  std::vector<std::size_t> head;
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    if (a.nodes[i].position.x > 860.0f && a.nodes[i].position.y < 175.0f && a.nodes[i].weight < 20.0f) head.push_back(i);
  ASSERT_GE(head.size(), 6u) << "at least three nodes per ear";
  EXPECT_GT(glm::distance(a.nodes[head[0]].position, b.nodes[head[0]].position), 20.0f) << "the head was lowered";
  for (const std::size_t i : head)
    for (const std::size_t j : head)
      EXPECT_NEAR(glm::distance(b.nodes[i].position, b.nodes[j].position), glm::distance(a.nodes[i].position, a.nodes[j].position),
                  0.05f)
          << i << "-" << j;
}

}  // namespace
}  // namespace sks::game

#include "systems/contour/contour_system.hpp"

#include <gtest/gtest.h>

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "components/structuring_gesture.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::systems {
namespace {

TEST(ContourSystem, FollowsTheSkeletonsRevision) {
  ecs::World w;
  update_contour(w);
  EXPECT_EQ(w.read_singleton<Contour>(), nullptr) << "no skeleton, no contour";
  w.singleton<Skeleton>() = contour::initial_skeleton();
  update_contour(w);
  const Contour* c = w.read_singleton<Contour>();
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->loops.size(), 1u);
  EXPECT_EQ(c->skeleton_revision, 1u);
  const std::uint64_t hash = w.state_hash().combined;
  update_contour(w);
  EXPECT_EQ(w.state_hash().combined, hash) << "same revision: nothing recomputed";

  Skeleton& s = w.singleton<Skeleton>();
  s.nodes[1].position.x += 100.0f;
  ++s.revision;
  const std::size_t before = w.read_singleton<Contour>()->loops[0].points.size();
  update_contour(w);
  EXPECT_EQ(w.read_singleton<Contour>()->skeleton_revision, 2u);
  EXPECT_GT(w.read_singleton<Contour>()->loops[0].points.size(), before) << "a longer shape";
}

TEST(ContourSystem, AStrokeWhoseBranchGrowsIntoAnotherPartMergesTheContourDuringTheStroke) {
  ecs::World w;
  Skeleton& s = w.singleton<Skeleton>();
  s.nodes = {{{400, 400}, 40}, {{800, 400}, 40}, {{600, 200}, 30}, {{700, 200}, 30}, {{600, 400}, 30}, {{600, 390}, 28}};
  s.edges = {{0, 1, 0}, {2, 3, 0}, {4, 5, 0}};
  s.revision = 1;
  update_contour(w);
  ASSERT_EQ(w.read_singleton<Contour>()->loops.size(), 2u);
  EXPECT_EQ(w.read_singleton<Contour>()->source_edges.size(), 3u) << "kept for the next tick's dirty region";
  w.singleton<StructuringGesture>().active = true;
  bool merged = false;
  for (int tick = 0; tick < 80; ++tick) {
    Skeleton& live = w.singleton<Skeleton>();
    live.nodes[5].position.y -= 2.0f;
    ++live.revision;
    update_contour(w);
    const Contour* c = w.read_singleton<Contour>();
    float spacing = 0.0f;
    const std::size_t fresh = contour::extract_contour(contour::SkeletonField(live), spacing).size();
    ASSERT_EQ(c->loops.size(), fresh) << "tick " << tick << ": the loops a full extraction gives";
    merged = merged || fresh == 1;
    EXPECT_EQ(c->source_edges.size(), live.edges.size());
  }
  EXPECT_TRUE(merged) << "the branch reached the part above during the stroke";
}

}  // namespace
}  // namespace sks::systems

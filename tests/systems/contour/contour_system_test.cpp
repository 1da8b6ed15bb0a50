#include "systems/contour/contour_system.hpp"

#include <gtest/gtest.h>

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "systems/contour/initial_shape.hpp"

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

}  // namespace
}  // namespace sks::systems

#include "systems/render/studio_overlay.hpp"

#include <gtest/gtest.h>

#include "components/contour.hpp"
#include "components/contour_reading.hpp"
#include "components/skeleton.hpp"
#include "components/studio_view.hpp"
#include "engine/platform/headless_context.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/contour/contour_reading_system.hpp"
#include "systems/studio/initial_shape.hpp"
#include "systems/render/stroke_renderer.hpp"

namespace sks::render {
namespace {

class StudioOverlay : public ::testing::Test {
 protected:
  void SetUp() override {
    world_.register_component<Skeleton>();
    world_.register_component<Contour>();
    world_.register_component<StudioView>();
    Skeleton& s = world_.singleton<Skeleton>() = contour::initial_skeleton();
    s.nodes.push_back({{500, 200}, 30});  // a detail straight up from the left node
    s.edges.push_back({0, 2, -1});
    Contour& c = world_.singleton<Contour>();
    c.loops = contour::extract_contour(contour::SkeletonField(s), c.spacing);
    systems::read_contour_curvature(world_);  // what the studio shows of the shape is read once, in the tick
    world_.singleton<StudioView>();
  }

  std::size_t vertex_count(bool rings) const {
    std::size_t n = 0;
    for (const OverlayBatch& b : build_studio_overlay(world_, 1.0f)) n += b.rings == rings ? b.vertices.size() : 0;
    return n;
  }

  ecs::World world_;
};

TEST_F(StudioOverlay, NothingUntilAKeyAsksForIt) { EXPECT_TRUE(build_studio_overlay(world_, 1.0f).empty()); }

TEST_F(StudioOverlay, TheSkeletonShowsEachRankInItsColourAndEachNodesDisc) {
  world_.singleton<StudioView>().show_skeleton = true;
  const std::vector<OverlayBatch> batches = build_studio_overlay(world_, 1.0f);
  bool main_rank = false, detail_rank = false;
  for (const OverlayBatch& b : batches) {
    if (b.rings) {
      EXPECT_EQ(b.vertices.size(), 6u * 3u) << "one ring quad per node";
      EXPECT_FLOAT_EQ(b.vertices[0].radii.x, 90.0f) << "the disc's radius is the node's weight";
    }
    main_rank = main_rank || (!b.rings && b.colour.b == style::rank_colours[0].b && b.colour.g == style::rank_colours[0].g);
    detail_rank = detail_rank || (!b.rings && b.colour.g == style::rank_colours[1].g && b.colour.r == style::rank_colours[1].r);
  }
  EXPECT_TRUE(main_rank);
  EXPECT_TRUE(detail_rank) << "rank -1 under rank 0 takes the second colour";
  EXPECT_EQ(vertex_count(true), 18u);
}

TEST_F(StudioOverlay, TheCodonsMarkEveryExtremumOfTheWord) {
  world_.singleton<StudioView>().show_codons = true;
  const std::vector<OverlayBatch> batches = build_studio_overlay(world_, 1.0f);
  EXPECT_GE(batches.size(), 2u) << "the word in ink and at least the M+ colour";
  EXPECT_EQ(vertex_count(true), 0u) << "no skeleton discs unless D asks";
}

TEST_F(StudioOverlay, TheCodonsAreWhatTheReadingSays) {
  world_.singleton<StudioView>().show_codons = true;
  const std::size_t with_codons = build_studio_overlay(world_, 1.0f).size();
  world_.singleton<ContourReading>().loops.clear();
  EXPECT_LT(build_studio_overlay(world_, 1.0f).size(), with_codons) << "drawing computes no curvature of its own";
}

TEST_F(StudioOverlay, TheRendererDrawsTheSkeletonOverThePaper) {
  platform::HeadlessContext context({1280, 720});
  StrokeRenderer renderer;
  // On the detail edge, inside the shape: paper without the overlay, the edge's colour with it.
  renderer.render(world_, 1280, 720);
  const gfx::Rgba8Image before = context.read_pixels();
  const int red_before = before.pixel(500, 280)[0];
  world_.singleton<StudioView>().show_skeleton = true;
  renderer.render(world_, 1280, 720);
  const gfx::Rgba8Image after = context.read_pixels();
  const std::uint8_t* edge = after.pixel(500, 280);
  EXPECT_GT(red_before, 240) << "paper";
  EXPECT_LT(edge[0], 100) << "the detail edge from (500, 360) up to (500, 200)";
  EXPECT_GT(edge[1], edge[0]) << "teal: rank -1";
}

}  // namespace
}  // namespace sks::render

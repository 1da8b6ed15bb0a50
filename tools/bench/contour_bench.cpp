#include <benchmark/benchmark.h>

#include "engine/core/prng.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "tests/support/random_skeleton.hpp"

namespace sks::bench {
namespace {

// Value and gradient at random points of the skeleton's bounding box; about the same cost at
// 10, 100 and 1000 edges thanks to the grid.
void BM_FieldValueAndGradient(benchmark::State& state) {
  const Skeleton skeleton = test::random_tree_skeleton(static_cast<std::uint32_t>(state.range(0)));
  const contour::SkeletonField field(skeleton);
  Prng prng(11);
  std::vector<glm::dvec2> points(4096);
  const glm::dvec2 lo = field.lower_corner();
  const glm::dvec2 hi = field.upper_corner();
  for (glm::dvec2& p : points) p = {lo.x + (hi.x - lo.x) * prng.next_unit_float(), lo.y + (hi.y - lo.y) * prng.next_unit_float()};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.sample(points[i]));
    i = (i + 1) % points.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FieldValueAndGradient)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kNanosecond);

// Field build, marching squares, Newton projection and resampling of the whole contour.
void BM_FullContourExtraction(benchmark::State& state) {
  const Skeleton skeleton = test::random_tree_skeleton(static_cast<std::uint32_t>(state.range(0)));
  std::size_t samples = 0;
  for (auto _ : state) {
    const contour::SkeletonField field(skeleton);
    float spacing = 0.0f;
    const auto loops = contour::extract_contour(field, spacing);
    samples = 0;
    for (const ContourLoop& loop : loops) samples += loop.points.size();
    benchmark::DoNotOptimize(samples);
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_FullContourExtraction)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench

namespace sks::bench {
namespace {

// One tick of a stroke: the newest node moves 2 px and the contour follows from the last one.
void BM_TrackContourOneTick(benchmark::State& state) {
  Skeleton skeleton = test::random_tree_skeleton(static_cast<std::uint32_t>(state.range(0)));
  Contour contour;
  contour.loops = contour::extract_contour(contour::SkeletonField(skeleton), contour.spacing);
  std::size_t samples = 0;
  float step = 2.0f;
  for (auto _ : state) {
    skeleton.nodes.back().position.x += step;
    step = -step;  // back and forth, so the shape stays the same size over the run
    const contour::SkeletonField field(skeleton);
    contour::track_contour(field, contour);
    samples = 0;
    for (const ContourLoop& loop : contour.loops) samples += loop.points.size();
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_TrackContourOneTick)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench

#include "systems/contour/contour_tracking.hpp"
#include "systems/contour/dirty_region.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::bench {
namespace {

// The same tick with the topology check: marching squares over the moved edge's support, compared
// with the tracked contour there (the check passes, so no tick extracts afresh).
void BM_TrackContourOneTickWithTopologyCheck(benchmark::State& state) {
  Skeleton skeleton = test::random_tree_skeleton(static_cast<std::uint32_t>(state.range(0)));
  Contour contour;
  contour.loops = contour::extract_contour(contour::SkeletonField(skeleton), contour.spacing);
  contour.source_edges = contour::source_edges(skeleton);
  std::size_t samples = 0;
  std::size_t afresh = 0;
  float step = 2.0f;
  for (auto _ : state) {
    skeleton.nodes.back().position.x += step;
    step = -step;
    const contour::SkeletonField field(skeleton);
    std::vector<ContourSourceEdge> edges = contour::source_edges(skeleton);
    if (contour::follow_skeleton_change(field, contour.source_edges, edges, contour) ==
        contour::TrackingOutcome::extracted_afresh)
      ++afresh;
    contour.source_edges = std::move(edges);
    samples = 0;
    for (const ContourLoop& loop : contour.loops) samples += loop.points.size();
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["afresh"] = static_cast<double>(afresh);
}
BENCHMARK(BM_TrackContourOneTickWithTopologyCheck)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench

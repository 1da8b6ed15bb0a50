#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include "systems/posture/beam_chain.hpp"
#include "systems/posture/characteristic_branch.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/posture/ghost_tracking.hpp"
#include "systems/posture/rigid_details.hpp"
#include "tests/support/random_skeleton.hpp"

namespace sks::bench {
namespace {

// One tick of a posturing drag, as the posturing and ghost systems do it: the beam solve, the
// details carried along, and the ghost contour followed from the last tick's, re-evaluated only
// where something moved. The branch is the one under the contour point nearest the skeleton's
// newest leaf, pushed 2 px back and forth.
void BM_PosturingTick(benchmark::State& state) {
  const Skeleton skeleton = test::random_tree_skeleton(static_cast<std::uint32_t>(state.range(0)));
  Contour ghost;
  ghost.loops = contour::extract_contour(contour::SkeletonField(skeleton), ghost.spacing);
  glm::vec2 grab = ghost.loops[0].points[0];
  for (const ContourLoop& loop : ghost.loops)
    for (const glm::vec2 p : loop.points)
      if (glm::distance(p, skeleton.nodes.back().position) < glm::distance(grab, skeleton.nodes.back().position)) grab = p;
  const posture::CharacteristicBranch branch = posture::characteristic_branch(skeleton, grab);
  std::vector<glm::vec2> posture;
  std::vector<float> widths;
  for (const std::uint32_t n : branch.nodes) {
    posture.push_back(skeleton.nodes[n].position);
    widths.push_back(skeleton.nodes[n].weight);
  }
  const std::vector<posture::Detail> details = posture::find_details(skeleton, branch.nodes);
  glm::vec2 push{2.0f, 1.0f};
  posture::GhostTrackingCounts counts;
  for (auto _ : state) {
    const std::vector<glm::vec2> next = posture::bend_chain(posture, widths, push);
    push = -push;
    const Skeleton posed = posture::pose_skeleton(skeleton, branch.nodes, next, details);
    benchmark::DoNotOptimize(posed.nodes.data());
    counts = posture::follow_posture({skeleton, branch.nodes, details, posture, next}, ghost);
    posture = next;
  }
  state.counters["evaluated"] = static_cast<double>(counts.projected);
  state.counters["branch_nodes"] = static_cast<double>(branch.nodes.size());
  std::size_t samples = 0;
  for (const ContourLoop& loop : ghost.loops) samples += loop.points.size();
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_PosturingTick)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sks::bench

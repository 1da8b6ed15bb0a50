#include "systems/posture/ghost_tracking.hpp"

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>

#include "systems/contour/axis_box.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::posture {

namespace {

constexpr int carried_none = -1;  // kept
constexpr int must_project = -2;

// Each edge's support box in a skeleton, and which detail (or none: -1) the edge moves with.
struct EdgeSupports {
  std::vector<contour::AxisBox> boxes;
  std::vector<int> detail;
};

EdgeSupports supports(const Skeleton& s, std::span<const std::int32_t> detail_of_node, const std::vector<bool>& on_branch) {
  EdgeSupports out;
  for (const SkeletonEdge& e : s.edges) {
    out.boxes.push_back(contour::edge_support(s, e));
    // An edge moves with a detail when one end is in it and the other is in it or on the branch.
    const std::int32_t da = detail_of_node[e.a];
    const std::int32_t db = detail_of_node[e.b];
    int detail = -1;
    if (da >= 0 && (db == da || on_branch[e.b])) detail = da;
    if (db >= 0 && (da == db || on_branch[e.a])) detail = db;
    out.detail.push_back(detail);
  }
  return out;
}

// What reaches p among the edges that changed: nothing (kept), only one detail's edges (carried
// by it), or anything else (projected). `changed[e]`: the edge moved between the two postures.
int classify(glm::dvec2 p, const EdgeSupports& s, const std::vector<bool>& changed,
             const std::vector<contour::AxisBox>& changed_region) {
  // Most of the outline lies beyond every changed edge: one look at a few boxes settles it.
  if (std::none_of(changed_region.begin(), changed_region.end(), [&](const contour::AxisBox& b) { return b.contains(p); }))
    return carried_none;
  int detail = carried_none;
  bool unchanged_reaches = false;
  for (std::size_t e = 0; e < s.boxes.size(); ++e) {
    if (!s.boxes[e].contains(p)) continue;
    if (!changed[e]) {
      unchanged_reaches = true;
      continue;
    }
    if (s.detail[e] < 0 || (detail >= 0 && detail != s.detail[e])) return must_project;
    detail = s.detail[e];
  }
  // A detail's move carries the iso-line only where nothing else adds to its field.
  if (detail >= 0 && unchanged_reaches) return must_project;
  return detail;
}

// Samples between a kept and a carried neighbour sit where the two regions meet: project them.
void widen_projection_to_seams(std::vector<int>& kind) {
  const std::size_t n = kind.size();
  std::vector<int> out = kind;
  for (std::size_t i = 0; i < n; ++i) {
    const int prev = kind[(i + n - 1) % n];
    const int next = kind[(i + 1) % n];
    if (kind[i] != must_project && ((prev != must_project && prev != kind[i]) || (next != must_project && next != kind[i])))
      out[i] = must_project;
  }
  kind = out;
}

}  // namespace

GhostTrackingCounts follow_posture(const PostureStep& step, Contour& ghost) {
  GhostTrackingCounts counts;
  const Skeleton before = pose_skeleton(step.base, step.branch, step.before, step.details);
  const Skeleton after = pose_skeleton(step.base, step.branch, step.after, step.details);
  const std::vector<RigidMove> moves_before = detail_moves(step.base, step.branch, step.before, step.details);
  const std::vector<RigidMove> moves_after = detail_moves(step.base, step.branch, step.after, step.details);
  std::vector<std::int32_t> detail_of_node(step.base.nodes.size(), -1);
  for (std::size_t k = 0; k < step.details.size(); ++k)
    for (const std::uint32_t n : step.details[k].nodes) detail_of_node[n] = static_cast<std::int32_t>(k);
  std::vector<bool> on_branch(step.base.nodes.size(), false);
  for (const std::uint32_t n : step.branch) on_branch[n] = true;
  const EdgeSupports supports_before = supports(before, detail_of_node, on_branch);
  std::vector<bool> changed(before.edges.size(), false);
  for (std::size_t e = 0; e < before.edges.size(); ++e) {
    const SkeletonEdge& edge = before.edges[e];
    changed[e] = before.nodes[edge.a].position != after.nodes[edge.a].position ||
                 before.nodes[edge.b].position != after.nodes[edge.b].position;
  }
  std::vector<contour::AxisBox> changed_boxes;
  for (std::size_t e = 0; e < changed.size(); ++e)
    if (changed[e]) changed_boxes.push_back(supports_before.boxes[e]);
  const std::vector<contour::AxisBox> changed_region = contour::merge_overlapping(std::move(changed_boxes));
  const contour::SkeletonField field(after);
  const double max_step = 0.5 * field.min_weight();
  for (ContourLoop& loop : ghost.loops) {
    std::vector<int> kind(loop.points.size());
    for (std::size_t i = 0; i < loop.points.size(); ++i) kind[i] = classify(glm::dvec2(loop.points[i]), supports_before, changed, changed_region);
    widen_projection_to_seams(kind);
    std::vector<glm::vec2> out;
    out.reserve(loop.points.size());
    // A run of projected samples is pulled onto the new iso-line and resampled between its fixed
    // neighbours; kept and carried samples go through as they are.
    std::vector<glm::dvec2> run;
    auto flush_run = [&] {
      if (run.empty()) return;
      for (glm::dvec2& p : run) p = contour::project_onto_contour(field, p, 2, max_step);
      for (const glm::dvec2& p : contour::resample_open_run(run, ghost.spacing))
        out.emplace_back(contour::project_onto_contour(field, p, 1, max_step));
      counts.projected += run.size();
      run.clear();
    };
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
      const glm::dvec2 p(loop.points[i]);
      if (kind[i] == must_project) {
        run.push_back(p);
        continue;
      }
      flush_run();
      if (kind[i] == carried_none) {
        out.push_back(loop.points[i]);
        ++counts.kept;
      } else {
        const std::size_t k = static_cast<std::size_t>(kind[i]);
        out.emplace_back(moves_after[k].apply(moves_before[k].undo(p)));
        ++counts.carried;
      }
    }
    flush_run();
    loop.points = std::move(out);
  }
  return counts;
}

}  // namespace sks::posture

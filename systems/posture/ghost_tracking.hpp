#pragma once
// Following a posturing drag's ghost contour from one posture to the next, re-evaluating only what
// moved (issue 4): a sample that no changed edge reaches is kept as it is; a sample reached only
// by the edges of one rigidly moved detail is carried by that detail's move, since the detail
// keeps its field in its own frame; only the rest (around the bending branch, or where a detail's
// field meets another's) is pulled onto the new iso-line, and those runs alone are resampled.

#include <cstddef>
#include <span>

#include "components/contour.hpp"
#include "components/skeleton.hpp"
#include "systems/posture/rigid_details.hpp"

namespace sks::posture {

struct PostureStep {
  const Skeleton& base;                  // the document's skeleton, before the drag
  std::span<const std::uint32_t> branch;  // head first
  std::span<const Detail> details;
  std::span<const glm::vec2> before;     // the branch's posture the ghost was made for
  std::span<const glm::vec2> after;      // and the new one
};

struct GhostTrackingCounts {
  std::size_t kept = 0;       // not reached by any change
  std::size_t carried = 0;    // moved with a rigid detail
  std::size_t projected = 0;  // evaluated: pulled onto the new iso-line (or resampled there)
};

GhostTrackingCounts follow_posture(const PostureStep& step, Contour& ghost);

}  // namespace sks::posture

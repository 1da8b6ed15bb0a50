#pragma once
// A posturing drag in progress (seed 000 §4.3): the characteristic branch grabbed, its current
// posture and the skeleton that posture gives (drawn as a ghost until the pen lifts). The
// document's Skeleton itself changes only when the drag is committed.

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"
#include "components/contour.hpp"
#include "components/skeleton.hpp"

namespace sks {

// A sub-tree hanging from the posturing branch, carried along rigidly (systems/posture/rigid_details).
struct PostureDetail {
  std::uint32_t at = 0;               // index in the branch of the node it hangs from
  std::vector<std::uint32_t> nodes;   // its nodes, the one joined to the branch first

  static constexpr auto fields() { return std::make_tuple(&PostureDetail::at, &PostureDetail::nodes); }
};

struct PosturingGesture {
  static constexpr std::uint16_t component_id = component_ids::posturing_gesture;
  static constexpr const char* component_name = "PosturingGesture";

  bool active = false;
  std::vector<std::uint32_t> branch;   // node indices, head b_0 first, tail last
  std::vector<glm::vec2> posture;      // the branch's node positions now, head first
  std::vector<PostureDetail> details;  // what hangs from it, found when it was grabbed
  std::int32_t rank = 0;               // its level of detail
  glm::vec2 tool{0.0f};                // the tool at the last tick: the next push is from here
  Skeleton posed;                      // the document's skeleton in this posture

  static constexpr auto fields() {
    return std::make_tuple(&PosturingGesture::active, &PosturingGesture::branch, &PosturingGesture::posture,
                           &PosturingGesture::details, &PosturingGesture::rank, &PosturingGesture::tool,
                           &PosturingGesture::posed);
  }
};

// The contour of PosturingGesture::posed while a drag goes on (the ghost); no loops otherwise.
struct GhostContour {
  static constexpr std::uint16_t component_id = component_ids::ghost_contour;
  static constexpr const char* component_name = "GhostContour";

  Contour contour;                // its skeleton_revision follows PosturingGesture::posed
  std::vector<glm::vec2> posture;  // the branch posture the contour was made for

  static constexpr auto fields() { return std::make_tuple(&GhostContour::contour, &GhostContour::posture); }
};

}  // namespace sks

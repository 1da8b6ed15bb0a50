#pragma once
// A structuring stroke in progress (seed 000 §4.2), or a material-removal stroke: the branch being
// captured and the skeleton as it was when the stroke started, to which a structuring branch is
// joined when the stroke ends (a carving branch stands alone).

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"
#include "components/skeleton.hpp"

namespace sks {

struct BranchGesture {
  std::vector<SkeletonNode> anchored;  // b_0 .. b_k
  SkeletonNode tip;                    // b_(k+1): follows the tool; its weight is the tool's radius
  glm::vec2 direction{1.0f, 0.0f};     // d at b_k, unit length

  static constexpr auto fields() {
    return std::make_tuple(&BranchGesture::anchored, &BranchGesture::tip, &BranchGesture::direction);
  }
};

struct StructuringGesture {
  static constexpr std::uint16_t component_id = component_ids::structuring_gesture;
  static constexpr const char* component_name = "StructuringGesture";

  bool active = false;
  bool carving = false;  // a material-removal stroke: the branch's edges carve (systems/structuring/carving.hpp)
  BranchGesture branch;
  Skeleton base;  // the skeleton before the stroke

  static constexpr auto fields() {
    return std::make_tuple(&StructuringGesture::active, &StructuringGesture::carving, &StructuringGesture::branch,
                           &StructuringGesture::base);
  }
};

}  // namespace sks

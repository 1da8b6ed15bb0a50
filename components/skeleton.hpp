#pragma once
// The contour studio's shape model: a planar skeleton graph whose convolution field's iso-line
// F = 1 is the contour. A node's weight is the radius of the shape around it (canvas pixels);
// an edge's rank is its level of detail (0 = the main structure; details have lower ranks than
// the edge they hang from). Carving edges (material removal) subtract their field instead.

#include <cstdint>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>

#include "components/component_ids.hpp"

namespace sks {

struct SkeletonNode {
  glm::vec2 position{0.0f};  // canvas pixels
  float weight = 1.0f;       // radius of the shape at this node, pixels

  static constexpr auto fields() { return std::make_tuple(&SkeletonNode::position, &SkeletonNode::weight); }
};

struct SkeletonEdge {
  std::uint32_t a = 0;  // node indices
  std::uint32_t b = 0;
  std::int32_t rank = 0;
  bool carves = false;  // a material-removal edge: its field is taken away from the shape's

  static constexpr auto fields() {
    return std::make_tuple(&SkeletonEdge::a, &SkeletonEdge::b, &SkeletonEdge::rank, &SkeletonEdge::carves);
  }
};

struct Skeleton {
  static constexpr std::uint16_t component_id = component_ids::skeleton;
  static constexpr const char* component_name = "Skeleton";

  std::vector<SkeletonNode> nodes;
  std::vector<SkeletonEdge> edges;
  std::uint32_t revision = 0;  // bumped by every change, so the contour knows when to follow

  static constexpr auto fields() {
    return std::make_tuple(&Skeleton::nodes, &Skeleton::edges, &Skeleton::revision);
  }
};

}  // namespace sks

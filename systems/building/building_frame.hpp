#pragma once
// A building's oriented bounding box with its skeleton: a vertical axis from the middle of its
// base to the middle of its top (buildings stand upright, so the box turns about y only), and two
// horizontal axes along and across its footprint's principal direction.

#include <span>

#include <glm/vec3.hpp>

namespace sks::building {

struct BuildingFrame {
  glm::dvec3 base{0.0};          // the skeleton's foot: the middle of the box's bottom face
  glm::dvec3 across{1, 0, 0};    // horizontal, along the footprint's longer principal direction
  glm::dvec3 up{0, 1, 0};
  glm::dvec3 depth{0, 0, -1};    // across x up: the frame (across, up, depth) is right-handed
  double height = 0.0;
  double half_across = 0.0;
  double half_depth = 0.0;
};

// The local coordinates of a point: along `across`, height above the base as a share of the
// height (0 at the base, 1 at the top), along `depth`.
struct FramePoint {
  double across = 0.0;
  double level = 0.0;
  double depth = 0.0;
};

// From the rest positions (world space, metres, y up). The principal direction comes from the
// footprint's 2x2 covariance with +, *, / and sqrt only, so it is the same everywhere. An empty or
// flat set gives a frame of zero height.
BuildingFrame fit_building_frame(std::span<const glm::vec3> positions);

FramePoint to_frame(const BuildingFrame& frame, const glm::dvec3& p);

}  // namespace sks::building

#pragma once
// Barr's global deformations applied along a building's skeleton (Barr 1984; research notes,
// render.md 1.4): a vertex at height share s and cross-section offset q from the skeleton goes to
//   p' = C(s) + R(s) sigma(s) T(s) q
// where C is the skeleton, stretched to lambda times the height and bent as a circular arc whose
// tangent turns by the bend angle from base to top toward the bend direction, R(s) turns the
// cross-section with the tangent, T(s) twists it about the vertical by twist * s, and sigma(s)
// widens it by the bumps (raised-cosine profiles: positive amounts inflate, negative deflate).
// Normals go through the cofactor of the Jacobian, n' ~ cof(J) n.
//
// Only +, -, *, /, sqrt and the portable sin and cos: the same bits everywhere.

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "components/building.hpp"
#include "systems/building/building_frame.hpp"

namespace sks::building {

inline constexpr double min_stretch = 0.1;
inline constexpr double max_stretch = 10.0;
inline constexpr double min_widening = 0.1;  // sigma never goes below this: a deflated part keeps a tenth of its width
// A bend is limited so that its radius stays 1/0.9 times the building's half-width in the bend
// direction: tighter, the inner side would fold through itself.
inline constexpr double max_bend_curvature_share = 0.9;

struct DeformedVertex {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 1.0, 0.0};  // unit
};

// What the deformation of one building needs per vertex, worked out once.
class SkeletonDeformation {
 public:
  SkeletonDeformation(const BuildingFrame& frame, const BuildingDeformation& deformation);

  glm::dvec3 position(const glm::dvec3& rest) const;
  // `rest_normal` need not be of unit length; the result is (or +y for a degenerate one).
  DeformedVertex vertex(const glm::dvec3& rest, const glm::dvec3& rest_normal) const;

  double bend_angle() const { return bend_; }  // radians, after the fold limit

 private:
  struct Section;  // the skeleton's state at one height
  Section section(double s) const;

  BuildingFrame frame_;
  BuildingDeformation deformation_;
  double length_ = 0.0;  // of the stretched skeleton
  double bend_ = 0.0;    // radians from base to top
  double twist_ = 0.0;   // radians from base to top
  glm::dvec3 lean_{1.0, 0.0, 0.0};   // horizontal unit: the bend direction
  glm::dvec3 hinge_{0.0, 0.0, 1.0};  // up x lean: the axis the bend turns about
};

// A whole mesh, positions and per-vertex rest normals of the same count.
void deform_mesh(const SkeletonDeformation& deformation, std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                 std::vector<glm::vec3>& deformed_positions, std::vector<glm::vec3>& deformed_normals);

}  // namespace sks::building

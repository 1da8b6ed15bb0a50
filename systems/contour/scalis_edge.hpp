#pragma once
// One skeleton edge's contribution to the SCALIS homothetic convolution field (Zanni et al. 2013):
//   F_edge(p) = NF * integral over the edge of (1/s(t)) K(|p - c(t)| / s(t)) dt,
//   K(u) = (1 - u^2/4)^3 for u < 2 (support 2s), s(t) linear between the end weights.
// With NF = 1/((32/35) * 2 * (3/4)^(7/2)) a straight edge of constant weight s has its iso-line
// F = 1 at distance exactly s: a node's weight is the shape's radius there, at every scale.
// The integral is 6-point Gauss-Legendre over the exactly clipped support, split so that the
// weight varies by at most 25% over each piece (relative error about 2e-7, notes/contour.md);
// splitting instead of the usual ln(s) substitution keeps transcendentals out of the simulation:
// only + - * / and sqrt, which IEEE 754 rounds the same everywhere.

#include <glm/vec2.hpp>

#include "systems/contour/axis_box.hpp"

namespace sks::contour {

inline constexpr double kernel_support = 2.0;  // k: a point of weight s reaches k*s
inline constexpr double iso_value = 1.0;
inline constexpr double field_normalisation = 1.4968340312323631;  // 1/((32/35) k (1 - 1/k^2)^(7/2)), k = 2

struct EdgeGeometry {
  glm::dvec2 a{0.0};
  glm::dvec2 b{0.0};
  double weight_a = 1.0;
  double weight_b = 1.0;
};

// Where the edge's field can be non-zero: its bounding box grown by the reach of its heavier end.
AxisBox support_box(const EdgeGeometry& edge);

// An edge with what every query needs worked out once (its frame, clamped weights, the
// support quadratic's constants), so the field's grid stores these and a query starts at the
// point-dependent part. The same operations in the same order as from EdgeGeometry: the results
// are the same bits.
struct PreparedEdge {
  PreparedEdge() = default;
  explicit PreparedEdge(const EdgeGeometry& edge);

  glm::dvec2 a{0.0};
  glm::dvec2 axis{0.0};  // unit vector a -> b
  double length = 0.0;   // 0 for an edge too short to integrate over
  double weight_a = 0.0;
  double slope = 0.0;              // weight change per pixel
  double support_alpha = 0.0;      // 1 - k^2 slope^2
  double support_beta_term = 0.0;  // k^2 weight_a slope
  double support_gamma_term = 0.0; // k^2 weight_a^2
};

struct FieldSample {
  double value = 0.0;
  glm::dvec2 gradient{0.0};
};

// Adds the edge's value and gradient at p into `sample`.
void accumulate_edge(const PreparedEdge& edge, glm::dvec2 p, FieldSample& sample);
void accumulate_edge(const EdgeGeometry& edge, glm::dvec2 p, FieldSample& sample);
// The value alone.
double edge_value(const PreparedEdge& edge, glm::dvec2 p);
double edge_value(const EdgeGeometry& edge, glm::dvec2 p);
// The value with 4-point quadrature (relative error about 2e-3): marching squares only needs the
// side of the iso-line, and Newton projection with the full field corrects the positions.
double coarse_edge_value(const PreparedEdge& edge, glm::dvec2 p);

}  // namespace sks::contour

#include "systems/building/skeleton_deformation.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "engine/core/portable_math.hpp"

namespace sks::building {

namespace {

constexpr double degrees = pi / 180.0;

// (1 - cos t) / t and sin t / t, by series near 0 where the quotients lose their digits.
double one_minus_cos_over(double t, double c) { return std::fabs(t) < 1e-4 ? t * (0.5 - t * t / 24.0) : (1.0 - c) / t; }
double sin_over(double t, double s) { return std::fabs(t) < 1e-4 ? 1.0 - t * t / 6.0 : s / t; }

// Rodrigues: v turned by the angle (c = cos, s = sin) about the unit axis.
glm::dvec3 turned(const glm::dvec3& v, const glm::dvec3& axis, double c, double s) {
  return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1.0 - c));
}

// The raised-cosine bump profile and its derivative, in u = (s - centre) / extent.
double bump(double u) { return std::fabs(u) < 1.0 ? 0.5 * (1.0 + portable_cos(pi * u)) : 0.0; }
double bump_slope(double u) { return std::fabs(u) < 1.0 ? -0.5 * pi * portable_sin(pi * u) : 0.0; }

glm::dvec3 normalised_or_up(const glm::dvec3& v) {
  const double length = std::sqrt(glm::dot(v, v));
  return length > 0.0 ? v / length : glm::dvec3{0.0, 1.0, 0.0};
}

}  // namespace

struct SkeletonDeformation::Section {
  glm::dvec3 point{0.0};    // C(s)
  glm::dvec3 tangent{0.0};  // dC/ds
  double bend_cos = 1.0, bend_sin = 0.0;
  double twist_cos = 1.0, twist_sin = 0.0;
  double widening = 1.0;    // sigma(s)
  double widening_slope = 0.0;
};

SkeletonDeformation::SkeletonDeformation(const BuildingFrame& frame, const BuildingDeformation& deformation)
    : frame_(frame), deformation_(deformation) {
  length_ = std::clamp(deformation.stretch, min_stretch, max_stretch) * frame.height;
  twist_ = deformation.twist_deg * degrees;
  const double direction = deformation.bend_direction_deg * degrees;
  // Anticlockwise from +x seen from above: 90 degrees is -z.
  lean_ = {portable_cos(direction), 0.0, -portable_sin(direction)};
  hinge_ = glm::cross(frame.up, lean_);
  double widest = 1.0;
  for (const DeformationBump& b : deformation.bumps) widest = std::max(widest, 1.0 + b.amount);
  const double reach = widest * (frame.half_across * std::fabs(glm::dot(lean_, frame.across)) +
                                 frame.half_depth * std::fabs(glm::dot(lean_, frame.depth)));
  const double limit = reach > 0.0 && length_ > 0.0 ? max_bend_curvature_share * length_ / reach : 0.0;
  bend_ = std::clamp(deformation.bend_angle_deg * degrees, -limit, limit);
  if (reach <= 0.0) bend_ = deformation.bend_angle_deg * degrees;  // a line of a building: nothing can fold
}

SkeletonDeformation::Section SkeletonDeformation::section(double s) const {
  Section x;
  const double theta = bend_ * s;
  x.bend_cos = portable_cos(theta);
  x.bend_sin = portable_sin(theta);
  x.point = frame_.base + (lean_ * one_minus_cos_over(theta, x.bend_cos) + frame_.up * sin_over(theta, x.bend_sin)) * (length_ * s);
  x.tangent = (lean_ * x.bend_sin + frame_.up * x.bend_cos) * length_;
  x.twist_cos = portable_cos(twist_ * s);
  x.twist_sin = portable_sin(twist_ * s);
  for (const DeformationBump& b : deformation_.bumps) {
    if (!(b.extent > 0.0)) continue;
    const double u = (s - b.height) / b.extent;
    x.widening += b.amount * bump(u);
    x.widening_slope += b.amount * bump_slope(u) / b.extent;
  }
  if (x.widening < min_widening) {
    x.widening = min_widening;
    x.widening_slope = 0.0;
  }
  return x;
}

glm::dvec3 SkeletonDeformation::position(const glm::dvec3& rest) const {
  if (!(frame_.height > 0.0)) return rest;
  const FramePoint f = to_frame(frame_, rest);
  const Section x = section(f.level);
  const glm::dvec3 offset = frame_.across * f.across + frame_.depth * f.depth;
  const glm::dvec3 twisted = turned(offset, frame_.up, x.twist_cos, x.twist_sin);
  return x.point + turned(twisted * x.widening, hinge_, x.bend_cos, x.bend_sin);
}

DeformedVertex SkeletonDeformation::vertex(const glm::dvec3& rest, const glm::dvec3& rest_normal) const {
  if (!(frame_.height > 0.0)) return {rest, normalised_or_up(rest_normal)};
  const FramePoint f = to_frame(frame_, rest);
  const Section x = section(f.level);
  const glm::dvec3 offset = frame_.across * f.across + frame_.depth * f.depth;
  const glm::dvec3 twisted = turned(offset, frame_.up, x.twist_cos, x.twist_sin);
  const glm::dvec3 shown = turned(twisted * x.widening, hinge_, x.bend_cos, x.bend_sin);
  const auto carry = [&](const glm::dvec3& v) { return turned(v, hinge_, x.bend_cos, x.bend_sin); };
  // The Jacobian's columns, per metre along across, up and depth.
  const glm::dvec3 along_across = carry(turned(frame_.across, frame_.up, x.twist_cos, x.twist_sin) * x.widening);
  const glm::dvec3 along_depth = carry(turned(frame_.depth, frame_.up, x.twist_cos, x.twist_sin) * x.widening);
  const glm::dvec3 along_up = (x.tangent + glm::cross(hinge_, shown) * bend_ + carry(twisted * x.widening_slope) +
                               carry(glm::cross(frame_.up, twisted) * (twist_ * x.widening))) /
                              frame_.height;
  // cof(J) n for n in the frame's coordinates (across, up, depth), a right-handed basis.
  const double na = glm::dot(rest_normal, frame_.across), nu = glm::dot(rest_normal, frame_.up), nd = glm::dot(rest_normal, frame_.depth);
  const glm::dvec3 normal = glm::cross(along_up, along_depth) * na + glm::cross(along_depth, along_across) * nu +
                            glm::cross(along_across, along_up) * nd;
  return {x.point + shown, normalised_or_up(normal)};
}

void deform_mesh(const SkeletonDeformation& deformation, std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                 std::vector<glm::vec3>& deformed_positions, std::vector<glm::vec3>& deformed_normals) {
  deformed_positions.resize(positions.size());
  deformed_normals.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const DeformedVertex v = deformation.vertex(glm::dvec3(positions[i]), i < normals.size() ? glm::dvec3(normals[i]) : glm::dvec3(0.0));
    deformed_positions[i] = glm::vec3(v.position);
    deformed_normals[i] = glm::vec3(v.normal);
  }
}

}  // namespace sks::building

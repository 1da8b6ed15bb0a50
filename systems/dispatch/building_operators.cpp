#include "systems/dispatch/building_operators.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/portable_math.hpp"

namespace sks::dispatch {

namespace {

constexpr double degrees = pi / 180.0;

double share(double part, double whole) { return whole > 0.0 ? part / whole : 0.0; }

}  // namespace

BuildingDeformation stretch(const BuildingDeformation& d, double stroke_height, double building_height, bool up) {
  BuildingDeformation out = d;
  const double s = share(stroke_height, building_height);
  out.stretch = std::clamp(up ? d.stretch * (1.0 + s) : d.stretch * (1.0 - 0.5 * s), 0.1, 10.0);
  return out;
}

BuildingDeformation bend(const BuildingDeformation& d, double stroke_width, double building_height, const glm::dvec3& camera_right,
                         bool toward_right) {
  BuildingDeformation out = d;
  // Leans as vectors on the ground, (cos, -sin) of the direction: the file's convention.
  const double old_direction = d.bend_direction_deg * degrees;
  double x = d.bend_angle_deg * portable_cos(old_direction), z = -d.bend_angle_deg * portable_sin(old_direction);
  const double length = std::sqrt(camera_right.x * camera_right.x + camera_right.z * camera_right.z);
  if (length <= 0.0) return out;
  const double amount = (toward_right ? 1.0 : -1.0) * bend_per_height_deg * share(stroke_width, building_height);
  x += amount * camera_right.x / length;
  z += amount * camera_right.z / length;
  const double angle = std::sqrt(x * x + z * z);
  out.bend_angle_deg = std::min(angle, max_bend_deg);
  out.bend_direction_deg = angle > 0.0 ? portable_atan2(-z, x) / degrees : d.bend_direction_deg;
  if (out.bend_direction_deg < 0.0) out.bend_direction_deg += 360.0;
  return out;
}

BuildingDeformation twist(const BuildingDeformation& d, double circle_size, double building_width, bool clockwise) {
  BuildingDeformation out = d;
  const double amount = twist_per_width_deg * share(circle_size, building_width);
  out.twist_deg = std::clamp(d.twist_deg + (clockwise ? -amount : amount), -max_twist_deg, max_twist_deg);
  return out;
}

BuildingDeformation bump(const BuildingDeformation& d, double level, double reach, bool inflate) {
  BuildingDeformation out = d;
  const double amount = std::clamp((inflate ? 1.0 : -1.0) * (0.1 + 0.4 * reach), max_deflation, max_inflation);
  const double height = std::clamp(level, 0.0, 1.0);
  std::size_t nearest = out.bumps.size();
  for (std::size_t i = 0; i < out.bumps.size(); ++i)
    if (nearest == out.bumps.size() || std::fabs(out.bumps[i].height - height) < std::fabs(out.bumps[nearest].height - height))
      nearest = i;
  const bool close = nearest < out.bumps.size() && std::fabs(out.bumps[nearest].height - height) <= 0.5 * out.bumps[nearest].extent;
  if (!close && out.bumps.size() < max_deformation_bumps) {
    out.bumps.push_back({height, bump_extent, amount});
    return out;
  }
  DeformationBump& into = out.bumps[nearest];
  into.amount = std::clamp(into.amount + amount, max_deflation, max_inflation);
  if (std::fabs(into.amount) < 1e-3) out.bumps.erase(out.bumps.begin() + static_cast<std::ptrdiff_t>(nearest));
  return out;
}

}  // namespace sks::dispatch

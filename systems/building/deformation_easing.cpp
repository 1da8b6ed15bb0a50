#include "systems/building/deformation_easing.hpp"

#include <algorithm>
#include <cmath>

namespace sks::building {

namespace {

double ease(double shown, double target, double landing) {
  const double next = shown + (target - shown) * easing_share;
  return std::fabs(target - next) < landing ? target : next;
}

// A compass direction turns the shorter way round: 350 degrees eases to 10 through 0.
double ease_direction(double shown, double target) {
  double gap = std::fmod(target - shown, 360.0);
  if (gap > 180.0) gap -= 360.0;
  if (gap <= -180.0) gap += 360.0;
  return std::fabs(gap * (1.0 - easing_share)) < landing_degrees ? target : shown + gap * easing_share;
}

DeformationBump ease(const DeformationBump& shown, const DeformationBump& target) {
  return {ease(shown.height, target.height, landing_share), ease(shown.extent, target.extent, landing_share),
          ease(shown.amount, target.amount, landing_share)};
}

}  // namespace

BuildingDeformation ease_toward(const BuildingDeformation& shown, const BuildingDeformation& target) {
  BuildingDeformation next;
  next.stretch = ease(shown.stretch, target.stretch, landing_stretch);
  next.bend_angle_deg = ease(shown.bend_angle_deg, target.bend_angle_deg, landing_degrees);
  next.bend_direction_deg = shown.bend_angle_deg == 0.0 ? target.bend_direction_deg
                                                        : ease_direction(shown.bend_direction_deg, target.bend_direction_deg);
  next.twist_deg = ease(shown.twist_deg, target.twist_deg, landing_degrees);
  const std::size_t count = std::max(shown.bumps.size(), target.bumps.size());
  for (std::size_t i = 0; i < count; ++i) {
    if (i >= shown.bumps.size()) {
      const DeformationBump& t = target.bumps[i];
      next.bumps.push_back(ease(DeformationBump{t.height, t.extent, 0.0}, t));
    } else if (i >= target.bumps.size()) {
      const DeformationBump& s = shown.bumps[i];
      const DeformationBump shrunk = ease(s, DeformationBump{s.height, s.extent, 0.0});
      if (shrunk.amount != 0.0) next.bumps.push_back(shrunk);
    } else {
      next.bumps.push_back(ease(shown.bumps[i], target.bumps[i]));
    }
  }
  return next;
}

}  // namespace sks::building

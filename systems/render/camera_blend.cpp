#include "systems/render/camera_blend.hpp"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>

namespace sks::render {

PresentationCamera blend_cameras(const PresentationCamera& before, const PresentationCamera& after, double t) {
  const float s = static_cast<float>(std::clamp(t, 0.0, 1.0));
  PresentationCamera out = after;
  out.position = before.position + (after.position - before.position) * s;
  out.orientation = glm::normalize(glm::slerp(before.orientation, after.orientation, s));
  out.yfov = before.yfov + (after.yfov - before.yfov) * s;
  return out;
}

}  // namespace sks::render

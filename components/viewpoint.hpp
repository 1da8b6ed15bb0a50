#pragma once
// One of the walkthrough's fixed viewpoints: a glTF camera node, in document order. The camera
// looks down its local -z with +y up, as in glTF.

#include <cstdint>
#include <string>
#include <tuple>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "components/component_ids.hpp"

namespace sks {

struct Viewpoint {
  static constexpr std::uint16_t component_id = component_ids::viewpoint;
  static constexpr const char* component_name = "Viewpoint";

  std::uint32_t order = 0;  // 0 for the first camera node in the file
  std::uint32_t node = 0;   // glTF node index
  std::string name;
  glm::vec3 position{0.0f};                          // world, metres
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};     // world rotation of the camera (w, x, y, z)
  bool orthographic = false;
  float yfov = 0.8f;          // perspective: vertical field of view, radians
  float aspect_ratio = 0.0f;  // 0: the viewport's
  float xmag = 1.0f;          // orthographic half extents, metres
  float ymag = 1.0f;
  float znear = 0.1f;
  float zfar = 0.0f;          // 0: infinite

  static constexpr auto fields() {
    return std::make_tuple(&Viewpoint::order, &Viewpoint::node, &Viewpoint::name, &Viewpoint::position,
                           &Viewpoint::orientation, &Viewpoint::orthographic, &Viewpoint::yfov,
                           &Viewpoint::aspect_ratio, &Viewpoint::xmag, &Viewpoint::ymag, &Viewpoint::znear,
                           &Viewpoint::zfar);
  }
};

// World to the space of a camera at `position` turned by `orientation` (looking down its -z).
inline glm::mat4 view_matrix(glm::vec3 position, glm::quat orientation) {
  return glm::inverse(glm::translate(glm::mat4(1.0f), position) * glm::mat4_cast(glm::normalize(orientation)));
}

inline glm::mat4 view_matrix(const Viewpoint& v) { return view_matrix(v.position, v.orientation); }

// The camera's projection for a picture `aspect` wide to 1 high (orthographic: ymag fixed, xmag
// following the aspect; perspective without zfar: infinite).
inline glm::mat4 projection_matrix(const Viewpoint& v, float aspect) {
  if (v.orthographic) return glm::ortho(-v.ymag * aspect, v.ymag * aspect, -v.ymag, v.ymag, v.znear, v.zfar > 0.0f ? v.zfar : 1e4f);
  if (v.zfar > 0.0f) return glm::perspective(v.yfov, aspect, v.znear, v.zfar);
  return glm::infinitePerspective(v.yfov, aspect, v.znear);
}

}  // namespace sks

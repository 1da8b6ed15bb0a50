#pragma once
// The site's sun, a singleton: the scene's first KHR_lights_punctual directional light, or a
// default afternoon sun when the file has none.

#include <cstdint>
#include <tuple>

#include <glm/vec3.hpp>

#include "components/component_ids.hpp"

namespace sks {

struct Sun {
  static constexpr std::uint16_t component_id = component_ids::sun;
  static constexpr const char* component_name = "Sun";

  glm::vec3 direction{-0.36f, -0.8f, -0.48f};  // unit, the way the light travels (world)
  glm::vec3 color{1.0f, 0.96f, 0.9f};         // linear
  float intensity = 3.0f;                     // lux, as KHR_lights_punctual
  bool from_file = false;                     // false: the default sun
  std::uint32_t node = 0;                     // the light's glTF node when from_file

  static constexpr auto fields() {
    return std::make_tuple(&Sun::direction, &Sun::color, &Sun::intensity, &Sun::from_file, &Sun::node);
  }
};

}  // namespace sks

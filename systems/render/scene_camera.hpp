#pragma once
// Where the scene is seen from: the PresentationCamera singleton (written by the camera system),
// or, without one, the first Viewpoint; a chosen viewpoint overrides both (headless renders of
// one viewpoint). The view looks down the camera's local -z with +y up, as glTF cameras do.

#include <cstdint>
#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "components/presentation_camera.hpp"
#include "engine/ecs/world.hpp"

namespace sks::render {

struct SceneCamera {
  glm::vec3 position{0.0f};
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
};

// `aspect`: width / height of the framebuffer; a viewpoint's own aspect ratio is ignored, so the
// picture is never stretched and its vertical field of view is kept. A World with no camera and
// no viewpoint is seen from PresentationCamera's defaults. Throws std::runtime_error when
// `viewpoint` names an order no Viewpoint has.
SceneCamera scene_camera(const ecs::World& world, float aspect, std::optional<std::uint32_t> viewpoint = {});

// The view of one presentation camera pose.
SceneCamera scene_camera(const PresentationCamera& camera, float aspect);

}  // namespace sks::render

#pragma once
// A move of the presentation camera to another viewpoint or a pose, asked for by a system that is
// not the camera (the presentation's gesture dispatch and keys): it lives on the asker's entity
// until the camera takes it, in the same tick (systems/camera/walkthrough.hpp), so no tick's state ever holds one.

#include <cstdint>
#include <tuple>

#include "components/component_ids.hpp"
#include "components/presentation_camera.hpp"

namespace sks {

struct CameraMoveRequest {
  static constexpr std::uint16_t component_id = component_ids::camera_move_request;
  static constexpr const char* component_name = "CameraMoveRequest";

  std::uint32_t viewpoint = 0;  // the walkthrough's order, wrapping around
  bool to_pose = false;         // to `pose` instead (a design's top view): the walkthrough stays where it was
  CameraPose pose;

  static constexpr auto fields() {
    return std::make_tuple(&CameraMoveRequest::viewpoint, &CameraMoveRequest::to_pose, &CameraMoveRequest::pose);
  }
};

}  // namespace sks

#include "systems/camera/walkthrough.hpp"

#include "components/camera_move_request.hpp"
#include "components/ground_design.hpp"
#include "components/presentation_camera.hpp"
#include "engine/ecs/take_all.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/keys.hpp"
#include "systems/camera/camera_system.hpp"

namespace sks::systems {

namespace {

// Every request is taken: the last one asked decides where the camera goes.
void take_move_requests(ecs::World& world) {
  for (const auto& [asker, request] : ecs::take_all<CameraMoveRequest>(world)) {
    if (request.to_pose) start_camera_move_to(world, request.pose);
    else start_camera_move(world, request.viewpoint);
  }
}

void walk_by_keys(ecs::World& world) {
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  // A design's top view stays put: its canvas is the ground the footprint is drawn on.
  if (frame == nullptr || world.read_singleton<GroundDesign>() != nullptr) return;
  for (const input::InputEvent& e : frame->events) {
    if (e.kind != input::EventKind::key_down || (e.mods & input::key_mod::ctrl) != 0) continue;
    const std::uint32_t count = viewpoint_count(world);
    if (count == 0) return;
    const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
    const std::uint32_t at = camera == nullptr ? 0 : camera->viewpoint;
    if (e.key == input::key::right || e.key == input::key::page_down || e.key == 'N') start_camera_move(world, at + 1);
    else if (e.key == input::key::left || e.key == input::key::page_up || e.key == 'P') start_camera_move(world, at + count - 1);
    else if (e.key == input::key::home) start_camera_move(world, 0);
  }
}

}  // namespace

void walk_viewpoints(ecs::World& world) {
  take_move_requests(world);
  walk_by_keys(world);
}

}  // namespace sks::systems

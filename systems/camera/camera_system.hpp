#pragma once
// The presentation camera (components/presentation_camera.hpp): it starts at the first viewpoint,
// and a move to another viewpoint runs over camera_move_ticks, the position along a straight line
// and the orientation by slerp, both eased in and out (smoothstep), ending exactly on the target
// viewpoint's pose (or a pose asked for). A move asked for during a move starts from where the
// camera is.

#include <cstdint>

#include "components/presentation_camera.hpp"
#include "engine/ecs/world.hpp"

namespace sks::systems {

inline constexpr std::uint32_t camera_move_ticks = 90;  // 1.5 s at 60 ticks per second

// One tick of the camera: creates it at viewpoint 0 if there is none yet, advances a move.
void move_camera(ecs::World& world);

// Asks for a move to viewpoint `order` (wrapping around the walkthrough); nothing without viewpoints.
void start_camera_move(ecs::World& world, std::uint32_t order);

// Asks for a move to `pose` (a design's top view); the walkthrough's viewpoint stays, so the next
// viewpoint is the one after the last. Nothing without viewpoints.
void start_camera_move_to(ecs::World& world, const CameraPose& pose);

// The number of viewpoints in the World.
std::uint32_t viewpoint_count(const ecs::World& world);

}  // namespace sks::systems

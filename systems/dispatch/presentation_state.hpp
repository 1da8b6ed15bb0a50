#pragma once
// What the presentation's keys and gesture dispatch share, inside systems/dispatch: the state
// machine's singleton, the selection, the HUD's feedback, and the requests they put to the camera
// and the layout (components on the state machine's own entity, which those systems take in the
// same tick: the dispatch calls no other system).

#include <cstdint>
#include <optional>
#include <string>

#include "components/camera_move_request.hpp"
#include "components/layout_request.hpp"
#include "components/presentation_mode.hpp"
#include "engine/ecs/world.hpp"

namespace sks::dispatch {

// The state machine, made the first time it is asked for.
PresentationMode& presentation_mode(ecs::World& world);

std::optional<ecs::Entity> selected_building(const ecs::World& world);
// Selects `building` (or nothing), since `tick`.
void select(ecs::World& world, std::optional<ecs::Entity> building, std::uint32_t tick);
std::string building_name(const ecs::World& world, ecs::Entity e);

// What the HUD says about the last stroke or key, and when it said it.
void give_feedback(const ecs::World& world, PresentationMode& mode, std::string text);

// A move to viewpoint `order` (wrapping around) or to a pose, which the walkthrough starts this tick.
void request_camera_move(ecs::World& world, std::uint32_t order);
void request_camera_move(ecs::World& world, const CameraMoveRequest& move);
bool camera_move_requested(const ecs::World& world);

// A start or stop of the automatic layout, which the layout takes this tick; a later request in
// the same tick replaces an earlier one.
void request_layout(ecs::World& world, LayoutAction action);
// Whether the layout runs after this tick: it runs now and no stop is asked, or a start is asked.
bool layout_will_run(const ecs::World& world);

}  // namespace sks::dispatch

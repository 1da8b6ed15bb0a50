#include "systems/dispatch/presentation_state.hpp"

#include <utility>

#include "components/automatic_layout.hpp"
#include "components/building.hpp"
#include "components/camera_move_request.hpp"
#include "components/selected.hpp"

namespace sks::dispatch {

namespace {

ecs::Entity mode_entity(const ecs::World& world) { return world.find_pool<PresentationMode>()->entities().front(); }

template <class Request>
void put_on_mode(ecs::World& world, const Request& request) {
  presentation_mode(world);
  const ecs::Entity asker = mode_entity(world);
  if (Request* asked = world.find<Request>(asker)) *asked = request;
  else world.emplace<Request>(asker, request);
}

}  // namespace

PresentationMode& presentation_mode(ecs::World& world) { return world.singleton<PresentationMode>(); }

std::optional<ecs::Entity> selected_building(const ecs::World& world) {
  const ecs::Pool<Selected>* pool = world.find_pool<Selected>();
  if (pool == nullptr || pool->size() == 0) return std::nullopt;
  return pool->entities().front();
}

void select(ecs::World& world, std::optional<ecs::Entity> building, std::uint32_t tick) {
  if (const std::optional<ecs::Entity> old = selected_building(world)) {
    if (building && *old == *building) return;
    world.remove<Selected>(*old);
  }
  if (building) world.emplace<Selected>(*building, Selected{tick});
}

std::string building_name(const ecs::World& world, ecs::Entity e) {
  const Building* b = world.find_read<Building>(e);
  return b == nullptr ? "?" : b->name;
}

void give_feedback(const ecs::World& world, PresentationMode& mode, std::string text) {
  sks::give_feedback(mode, std::move(text), world.tick());
}

void request_camera_move(ecs::World& world, std::uint32_t order) { put_on_mode(world, CameraMoveRequest{order, false, {}}); }

void request_camera_move(ecs::World& world, const CameraMoveRequest& move) { put_on_mode(world, move); }

bool camera_move_requested(const ecs::World& world) {
  const ecs::Pool<CameraMoveRequest>* pool = world.find_pool<CameraMoveRequest>();
  return pool != nullptr && !pool->empty();
}

void request_layout(ecs::World& world, LayoutAction action) { put_on_mode(world, LayoutRequest{action}); }

bool layout_will_run(const ecs::World& world) {
  const ecs::Pool<LayoutRequest>* requests = world.find_pool<LayoutRequest>();
  if (requests != nullptr && !requests->empty()) return requests->read_at(static_cast<std::uint32_t>(requests->size() - 1)).action == LayoutAction::start;
  const AutomaticLayout* layout = world.read_singleton<AutomaticLayout>();
  return layout != nullptr && layout->running();
}

}  // namespace sks::dispatch

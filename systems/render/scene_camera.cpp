#include "systems/render/scene_camera.hpp"

#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "components/presentation_camera.hpp"
#include "components/viewpoint.hpp"

namespace sks::render {

namespace {

SceneCamera from_viewpoint(const Viewpoint& v, float aspect) { return {v.position, view_matrix(v), projection_matrix(v, aspect)}; }

// The viewpoint of that order, or of the lowest order when none is asked for; null if there is none.
const Viewpoint* find_viewpoint(const ecs::World& world, std::optional<std::uint32_t> order) {
  const ecs::Pool<Viewpoint>* pool = world.find_pool<Viewpoint>();
  if (pool == nullptr) return nullptr;
  const Viewpoint* best = nullptr;
  for (std::uint32_t pos = 0; pos < pool->size(); ++pos) {
    const Viewpoint& v = pool->read_at(pos);
    if (order ? v.order == *order : (best == nullptr || v.order < best->order)) best = &v;
    if (order && best != nullptr) break;
  }
  return best;
}

}  // namespace

SceneCamera scene_camera(const ecs::World& world, float aspect, std::optional<std::uint32_t> viewpoint) {
  if (viewpoint) {
    const Viewpoint* v = find_viewpoint(world, viewpoint);
    if (v == nullptr) {
      const ecs::Pool<Viewpoint>* pool = world.find_pool<Viewpoint>();
      throw std::runtime_error("viewpoint " + std::to_string(*viewpoint) + ": the scene has " +
                               std::to_string(pool != nullptr ? pool->size() : 0) + " viewpoints");
    }
    return from_viewpoint(*v, aspect);
  }
  const PresentationCamera* presentation = world.read_singleton<PresentationCamera>();
  if (presentation == nullptr) {
    if (const Viewpoint* first = find_viewpoint(world, std::nullopt)) return from_viewpoint(*first, aspect);
  }
  return scene_camera(presentation != nullptr ? *presentation : PresentationCamera{}, aspect);
}

SceneCamera scene_camera(const PresentationCamera& c, float aspect) {
  return {c.position, view_matrix(c.position, c.orientation), glm::perspective(c.yfov, aspect, c.znear, c.zfar)};
}

}  // namespace sks::render

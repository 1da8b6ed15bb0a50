#include "systems/camera/camera_system.hpp"

#include <limits>
#include <optional>

#include <glm/common.hpp>

#include "components/presentation_camera.hpp"
#include "components/scene_mesh.hpp"
#include "components/viewpoint.hpp"
#include "systems/camera/quaternion_slerp.hpp"

namespace sks::systems {

namespace {

std::optional<Viewpoint> viewpoint_at(const ecs::World& world, std::uint32_t order) {
  const ecs::Pool<Viewpoint>* pool = world.find_pool<Viewpoint>();
  if (pool == nullptr) return std::nullopt;
  for (std::uint32_t i = 0; i < pool->size(); ++i)
    if (pool->read_at(i).order == order) return pool->read_at(i);
  return std::nullopt;
}

CameraPose pose_of(const Viewpoint& v, const PresentationCamera& camera) {
  return {v.position, v.orientation, v.yfov, v.znear, v.zfar > 0.0f ? v.zfar : camera.zfar};
}

void place_at(PresentationCamera& camera, const CameraPose& pose) {
  camera.position = pose.position;
  camera.orientation = pose.orientation;
  camera.yfov = pose.yfov;
  camera.znear = pose.znear;
  camera.zfar = pose.zfar;
}

// The middle of the bounding box of everything drawn, at ground level, or the origin for an empty site.
glm::vec3 site_centre(const ecs::World& world) {
  const ecs::Pool<SceneMesh>* pool = world.find_pool<SceneMesh>();
  if (pool == nullptr) return glm::vec3(0.0f);
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (std::uint32_t i = 0; i < pool->size(); ++i) {
    const SceneMesh& mesh = pool->read_at(i);
    if (mesh.empty()) continue;
    lo = glm::min(lo, mesh.lo);
    hi = glm::max(hi, mesh.hi);
  }
  if (!(lo.x <= hi.x)) return glm::vec3(0.0f);
  return {0.5f * (lo.x + hi.x), lo.y, 0.5f * (lo.z + hi.z)};
}

// The camera, placed at the first viewpoint when there is none yet; false without viewpoints.
bool ensure_camera(ecs::World& world) {
  if (world.read_singleton<PresentationCamera>() != nullptr) return true;
  const std::optional<Viewpoint> first = viewpoint_at(world, 0);
  if (!first) return false;
  PresentationCamera& camera = world.singleton<PresentationCamera>();
  camera.target = pose_of(*first, camera);
  place_at(camera, camera.target);
  camera.orbit_centre = site_centre(world);
  return true;
}

// Smoothstep: the move starts and ends at rest.
double eased(double t) { return t * t * (3.0 - 2.0 * t); }

void start_move(PresentationCamera& camera, const ecs::World& world, const CameraPose& target) {
  camera.target = target;
  camera.from_position = camera.position;
  camera.orbit_centre = site_centre(world);
  camera.from_orientation = camera.orientation;
  camera.from_yfov = camera.yfov;
  camera.move_tick = 0;
  camera.move_ticks = camera_move_ticks;
}

}  // namespace

std::uint32_t viewpoint_count(const ecs::World& world) {
  const ecs::Pool<Viewpoint>* pool = world.find_pool<Viewpoint>();
  return pool == nullptr ? 0 : static_cast<std::uint32_t>(pool->size());
}

void move_camera(ecs::World& world) {
  if (world.read_singleton<PresentationCamera>() == nullptr) {
    ensure_camera(world);
    return;
  }
  if (!world.read_singleton<PresentationCamera>()->moving()) return;
  PresentationCamera& camera = world.singleton<PresentationCamera>();
  const CameraPose& target = camera.target;
  ++camera.move_tick;
  if (camera.move_tick >= camera.move_ticks) {
    place_at(camera, target);
    camera.move_tick = camera.move_ticks = 0;
    return;
  }
  const double u = eased(static_cast<double>(camera.move_tick) / static_cast<double>(camera.move_ticks));
  camera.position = glm::vec3(camera::swing(glm::dvec3(camera.orbit_centre), glm::dvec3(camera.from_position), glm::dvec3(target.position), u));
  camera.orientation = glm::quat(camera::slerp(glm::dquat(camera.from_orientation), glm::dquat(target.orientation), u));
  camera.yfov = static_cast<float>(camera.from_yfov + (static_cast<double>(target.yfov) - camera.from_yfov) * u);
}

void start_camera_move(ecs::World& world, std::uint32_t order) {
  const std::uint32_t count = viewpoint_count(world);
  if (count == 0 || !ensure_camera(world)) return;
  PresentationCamera& camera = world.singleton<PresentationCamera>();
  camera.viewpoint = order % count;
  start_move(camera, world, pose_of(*viewpoint_at(world, camera.viewpoint), camera));
}

void start_camera_move_to(ecs::World& world, const CameraPose& pose) {
  if (!ensure_camera(world)) return;
  start_move(world.singleton<PresentationCamera>(), world, pose);
}

}  // namespace sks::systems

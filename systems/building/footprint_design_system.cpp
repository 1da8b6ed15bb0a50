#include "systems/building/footprint_design_system.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "components/building.hpp"
#include "components/contour.hpp"
#include "components/deformed_mesh.hpp"
#include "components/drawn_building.hpp"
#include "components/ground_design.hpp"
#include "components/posturing_gesture.hpp"
#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "components/scene_mesh.hpp"
#include "components/selected.hpp"
#include "components/shown_deformation.hpp"
#include "components/skeleton.hpp"
#include "components/skeleton_history.hpp"
#include "components/structuring_gesture.hpp"
#include "components/tool.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/pen_phase.hpp"
#include "systems/building/footprint_oval.hpp"
#include "systems/building/raised_mesh.hpp"

namespace sks::systems {

namespace {

// What a typical building of the site is: its mean height and importance (rounded).
struct Typical {
  double height = default_building_height;
  std::uint8_t importance = 5;
  std::uint32_t designed = 0;  // buildings designed so far
};

Typical typical_building(ecs::World& world) {
  Typical typical;
  double heights = 0.0, importances = 0.0;
  std::uint32_t count = 0;
  world.view<const Building, const SceneMesh>().each([&](ecs::Entity e, const Building& b, const SceneMesh& mesh) {
    if (mesh.empty()) return;
    heights += static_cast<double>(mesh.hi.y - mesh.lo.y);
    importances += b.importance;
    ++count;
    if (world.has<DrawnBuilding>(e)) ++typical.designed;
  });
  if (count == 0) return typical;
  typical.height = heights / count;
  typical.importance = static_cast<std::uint8_t>(std::lround(importances / count));
  return typical;
}

MeshShape shape_of(building::RaisedMesh raised) {
  MeshShape shape;
  shape.positions = std::move(raised.positions);
  shape.normals = std::move(raised.normals);
  shape.indices = std::move(raised.indices);
  paint_whole(shape, plain_material(building::raised_building_colour));
  return shape;
}

void say(ecs::World& world, std::string text) { give_feedback(world.singleton<PresentationMode>(), std::move(text), world.tick()); }

// The design's footprint raised (centred on its centroid) or its profile revolved (on its axis'
// foot); nothing, and the reason said, when it cannot be.
std::optional<building::RaisedMesh> raised_footprint(ecs::World& world, const GroundDesign& design, double height) {
  const Contour& shape = *world.read_singleton<Contour>();
  try {
    return design.profile ? building::revolve_profile(shape, design.metres_per_pixel)
                          : building::raise_footprint(shape, design.metres_per_pixel, height);
  } catch (const std::invalid_argument& e) {
    say(world, std::string(design.profile ? "the profile cannot be revolved: " : "the footprint cannot be raised: ") + e.what());
    return std::nullopt;
  }
}

void raise_new(ecs::World& world, const GroundDesign& design) {
  const Typical typical = typical_building(world);
  std::optional<building::RaisedMesh> raised = raised_footprint(world, design, typical.height);
  if (!raised) {
    world.singleton<PresentationMode>().state = PresentationState::viewing;  // nothing to select
    return;
  }
  const glm::dvec2 at = ground_at(design, raised->centre_pixels);
  const glm::mat4 placed = glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(at.x), 0.0f, static_cast<float>(at.y)));
  DrawnBuilding drawn{*world.read_singleton<Skeleton>(), design.metres_per_pixel, typical.height, at, raised->centre_pixels, design.profile};
  Building building{unsaved_node, "designed " + std::to_string(typical.designed + 1), typical.importance, {}};
  const ecs::Entity e = world.create();
  world.emplace<SceneMesh>(e, place_shape(shape_of(std::move(*raised)), placed));
  world.emplace<Building>(e, std::move(building));
  world.emplace<DrawnBuilding>(e, std::move(drawn));
  world.emplace<Selected>(e, Selected{static_cast<std::uint32_t>(world.tick())});
}

// A designed building's new rest shape. Its mesh's origin stays where it stands (a file's node
// keeps its transform): the new footprint's offset from it goes into the shape. It is shown anew,
// its deformation applied on top without easing from the old shape.
void raise_again(ecs::World& world, const GroundDesign& design) {
  const ecs::Entity e = design.reshaping;
  const DrawnBuilding* drawn = world.find_read<DrawnBuilding>(e);
  if (drawn == nullptr || !world.has<SceneMesh>(e)) return;
  // A profile has no height of its own to raise a footprint to (R turned it into one): the site's.
  const double height = drawn->height > 0.0 ? drawn->height : typical_building(world).height;
  std::optional<building::RaisedMesh> raised = raised_footprint(world, design, height);
  if (!raised) return;
  const glm::dvec2 centre = ground_at(design, raised->centre_pixels);
  const glm::vec3 offset(static_cast<float>(centre.x - drawn->at.x), 0.0f, static_cast<float>(centre.y - drawn->at.y));
  for (glm::vec3& p : raised->positions) p += offset;
  const glm::mat4 placed = world.read<SceneMesh>(e).transform;
  world.get<SceneMesh>(e) = place_shape(shape_of(std::move(*raised)), placed);
  DrawnBuilding& now = world.get<DrawnBuilding>(e);
  now.footprint = *world.read_singleton<Skeleton>();
  now.origin_pixel = canvas_centre;
  now.height = height;
  now.profile = design.profile;
  world.remove<ShownDeformation>(e);
  world.remove<DeformedMesh>(e);
}

// A singleton lives on an entity of its own: dropping it drops the entity.
template <class T>
void drop(ecs::World& world) {
  const ecs::Pool<T>* pool = world.find_pool<T>();
  if (pool != nullptr && !pool->empty()) world.destroy(pool->entities().front());
}

void end_design(ecs::World& world, const GroundDesign& design) {
  if (design.end == DesignEnd::raise && world.read_singleton<Contour>() != nullptr && world.read_singleton<Skeleton>() != nullptr) {
    if (design.reshaping.is_null()) raise_new(world, design);
    else raise_again(world, design);
  }
  drop<Skeleton>(world);
  drop<Contour>(world);
  drop<SkeletonHistory>(world);
  drop<StructuringGesture>(world);
  drop<PosturingGesture>(world);
  drop<GhostContour>(world);
  drop<Tool>(world);
  drop<GroundDesign>(world);
}

// The footprint to shape, once the camera has arrived at the top view: a designed building's
// again, its origin at the canvas' centre; or the studio's oval where the pen first touches.
void place_footprint(ecs::World& world, const GroundDesign& design) {
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || (camera != nullptr && camera->moving())) return;
  if (const DrawnBuilding* drawn = design.reshaping.is_null() ? nullptr : world.find_read<DrawnBuilding>(design.reshaping)) {
    Skeleton again = drawn->footprint;
    const glm::vec2 shift(canvas_centre - drawn->origin_pixel);
    for (SkeletonNode& n : again.nodes) n.position += shift;
    again.revision = 1;
    world.singleton<Skeleton>() = std::move(again);
    return;
  }
  for (const input::InputEvent& e : frame->events)
    if (input::tip_phase(e) == input::PenPhase::press) {
      world.singleton<Skeleton>() = building::oval_spanning(glm::dvec2(input::pen_position(e)), new_footprint_length / design.metres_per_pixel,
                                                            new_footprint_width / design.metres_per_pixel);
      say(world, "design: inside grows, the outline bends, outside carves; B raises it");
      return;
    }
}

}  // namespace

void design_footprint(ecs::World& world) {
  const GroundDesign* design = world.read_singleton<GroundDesign>();
  if (design == nullptr) return;
  if (design->end != DesignEnd::none) {
    const GroundDesign ending = *design;
    end_design(world, ending);
  } else if (world.read_singleton<Skeleton>() == nullptr) {
    place_footprint(world, *design);
  }
}

}  // namespace sks::systems

#include "systems/building/footprint_design_system.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "components/building.hpp"
#include "components/contour.hpp"
#include "components/drawn_building.hpp"
#include "components/ground_design.hpp"
#include "components/posturing_gesture.hpp"
#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "components/scene_mesh.hpp"
#include "components/selected.hpp"
#include "components/skeleton.hpp"
#include "components/skeleton_history.hpp"
#include "components/structuring_gesture.hpp"
#include "components/tool.hpp"
#include "engine/input/input_frame.hpp"
#include "engine/input/pen_phase.hpp"
#include "systems/building/raised_mesh.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::systems {

namespace {

// The studio's oval (systems/studio/initial_shape.hpp): one segment along x, both nodes of one radius.
Skeleton oval(glm::dvec2 at, double half_segment, double radius) {
  Skeleton s;
  const auto w = static_cast<float>(radius);
  s.nodes = {{glm::vec2(at - glm::dvec2(half_segment, 0.0)), w}, {glm::vec2(at + glm::dvec2(half_segment, 0.0)), w}};
  s.edges = {{0, 1, 0}};
  s.revision = 1;
  return s;
}

// Bisection for the x in [low, high] where a rising `f` reaches `target`.
template <class F>
double solve_rising(F&& f, double target, double low, double high) {
  for (int i = 0; i < 40; ++i) {
    const double middle = 0.5 * (low + high);
    (f(middle) < target ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

// How far from the oval's middle its contour (F = 1) lies along a unit direction.
double reach(const Skeleton& s, glm::dvec2 middle, glm::dvec2 direction, double limit) {
  const contour::SkeletonField field(s);
  return solve_rising([&](double t) { return -field.value(middle + direction * t); }, -1.0, 0.0, limit);
}

// The oval around `at` whose contour spans `length` along x and `width` along z (pixels): the
// field's iso-line lies inside the nodes' radius, by how much depends on the kernel, so the radius
// and the segment are solved for on the field itself.
Skeleton oval_spanning(glm::dvec2 at, double length, double width) {
  const double half_length = 0.5 * length, half_width = 0.5 * width;
  const auto segment_for = [&](double radius) {
    return solve_rising([&](double half) { return reach(oval(at, half, radius), at, {1.0, 0.0}, 4.0 * length); }, half_length,
                        0.5, half_length);
  };
  const double radius = solve_rising([&](double r) { return reach(oval(at, segment_for(r), r), at, {0.0, 1.0}, 4.0 * width); },
                                     half_width, 0.25 * half_width, 4.0 * half_width);
  return oval(at, segment_for(radius), radius);
}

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

void say(ecs::World& world, std::string text) {
  PresentationMode& mode = world.singleton<PresentationMode>();
  mode.feedback = std::move(text);
  mode.feedback_tick = static_cast<std::uint32_t>(world.tick());
}

void raise(ecs::World& world, const GroundDesign& design) {
  const Contour* contour = world.read_singleton<Contour>();
  const Skeleton* skeleton = world.read_singleton<Skeleton>();
  if (contour == nullptr || skeleton == nullptr) return;
  const Typical typical = typical_building(world);
  building::RaisedMesh raised;
  try {
    raised = building::raise_footprint(*contour, design.metres_per_pixel, typical.height);
  } catch (const std::invalid_argument& e) {
    say(world, std::string("the footprint cannot be raised: ") + e.what());
    world.singleton<PresentationMode>().state = PresentationState::viewing;  // nothing to select
    return;
  }
  const glm::dvec2 at = ground_at(design, raised.centre_pixels);
  const glm::mat4 placed = glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(at.x), 0.0f, static_cast<float>(at.y)));
  DrawnBuilding drawn{*skeleton, design.metres_per_pixel, typical.height, at};
  Building building{unsaved_node, "designed " + std::to_string(typical.designed + 1), typical.importance, {}};
  const ecs::Entity e = world.create();
  world.emplace<SceneMesh>(e, place_shape(shape_of(std::move(raised)), placed));
  world.emplace<Building>(e, std::move(building));
  world.emplace<DrawnBuilding>(e, std::move(drawn));
  world.emplace<Selected>(e, Selected{static_cast<std::uint32_t>(world.tick())});
}

// A singleton lives on an entity of its own: dropping it drops the entity.
template <class T>
void drop(ecs::World& world) {
  const ecs::Pool<T>* pool = world.find_pool<T>();
  if (pool != nullptr && !pool->empty()) world.destroy(pool->entities().front());
}

void end_design(ecs::World& world, const GroundDesign& design) {
  if (design.end == DesignEnd::raise) raise(world, design);
  drop<Skeleton>(world);
  drop<Contour>(world);
  drop<SkeletonHistory>(world);
  drop<StructuringGesture>(world);
  drop<PosturingGesture>(world);
  drop<GhostContour>(world);
  drop<Tool>(world);
  drop<GroundDesign>(world);
}

// The first touch on the ground, once the camera has arrived at the top view.
void place_footprint(ecs::World& world, const GroundDesign& design) {
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  const input::InputFrame* frame = world.read_singleton<input::InputFrame>();
  if (frame == nullptr || (camera != nullptr && camera->moving())) return;
  for (const input::InputEvent& e : frame->events)
    if (input::tip_phase(e) == input::PenPhase::press) {
      world.singleton<Skeleton>() = oval_spanning(glm::dvec2(input::pen_position(e)), new_footprint_length / design.metres_per_pixel,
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

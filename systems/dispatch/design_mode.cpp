#include "systems/dispatch/design_mode.hpp"

#include <cmath>

#include "components/camera_move_request.hpp"
#include "components/contour.hpp"
#include "components/drawn_building.hpp"
#include "components/ground_design.hpp"
#include "engine/core/portable_math.hpp"
#include "systems/dispatch/presentation_state.hpp"
#include "systems/presentation/screen_projection.hpp"

namespace sks::dispatch {

namespace {

// Farther than this the view's centre is on the horizon, not on the site.
constexpr double farthest_centre = 1000.0;

// The ground (y = 0) under the canvas' centre, or the site's centre where the view looks past it.
glm::dvec2 ground_under_view(const PresentationCamera& camera) {
  const presentation::ScreenProjection projection(camera);
  const glm::dvec2 middle(0.5 * presentation::canvas_width, 0.5 * presentation::canvas_height);
  const glm::dvec3 from = projection.ray_origin(middle), along = projection.ray_direction(middle);
  if (along.y < -1e-3) {
    const double t = -from.y / along.y;
    const glm::dvec3 hit = from + along * t;
    if (t < farthest_centre) return {hit.x, hit.z};
  }
  return {camera.orbit_centre.x, camera.orbit_centre.z};
}

bool has_footprint(const ecs::World& world) {
  const Contour* contour = world.read_singleton<Contour>();
  return contour != nullptr && !contour->loops.empty();
}

}  // namespace

CameraPose top_view(glm::dvec2 centre, double metres_per_pixel, float yfov) {
  const double half = 0.5 * static_cast<double>(yfov);
  // Half the canvas' height spans half the field of view: at this height it is 360 pixels of ground.
  const double height = 0.5 * presentation::canvas_height * metres_per_pixel * portable_cos(half) / portable_sin(half);
  CameraPose pose;
  pose.position = glm::vec3(static_cast<float>(centre.x), static_cast<float>(height), static_cast<float>(centre.y));
  // A quarter turn about +x, backwards: the camera's -z looks down, its +y points north (-z).
  pose.orientation = glm::quat(0.70710678f, -0.70710678f, 0.0f, 0.0f);
  pose.yfov = yfov;
  pose.znear = 0.5f;
  pose.zfar = static_cast<float>(std::max(2000.0, 4.0 * height));
  return pose;
}

void enter_design(ecs::World& world, PresentationMode& mode) {
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  if (camera == nullptr) return;
  GroundDesign design;
  design.centre = ground_under_view(*camera);
  design.metres_per_pixel = design_metres_per_pixel;
  design.return_viewpoint = camera->viewpoint;
  const std::optional<ecs::Entity> selected = selected_building(world);
  const DrawnBuilding* drawn = selected ? world.find_read<DrawnBuilding>(*selected) : nullptr;
  if (drawn != nullptr) {
    // Its footprint again, at the scale it was drawn at, centred where its mesh stands.
    design.centre = drawn->at;
    design.metres_per_pixel = drawn->metres_per_pixel;
    design.reshaping = *selected;
    design.profile = drawn->profile;
  }
  CameraMoveRequest move;
  move.to_pose = true;
  move.pose = top_view(design.centre, design.metres_per_pixel, camera->yfov);
  world.singleton<GroundDesign>() = design;
  request_camera_move(world, move);
  select(world, std::nullopt, 0);
  mode.state = PresentationState::design;
  give_feedback(world, mode, drawn != nullptr ? "design: reshaping " + building_name(world, design.reshaping) + "; B raises it again, Esc leaves"
                                              : "design: touch the ground to start a footprint; B raises it, Esc leaves");
}

void leave_design(ecs::World& world, PresentationMode& mode, bool raise) {
  GroundDesign& design = world.singleton<GroundDesign>();
  const bool raised = raise && has_footprint(world);
  const ecs::Entity reshaped = design.reshaping;
  design.end = raised ? DesignEnd::raise : DesignEnd::cancel;
  request_camera_move(world, design.return_viewpoint);
  if (!reshaped.is_null()) {
    // The building it reshaped is selected again, whether raised anew or left as it was.
    select(world, reshaped, static_cast<std::uint32_t>(world.tick()));
    mode.state = PresentationState::sketch;
    give_feedback(world, mode, (raised ? "raised " : "left as it was: ") + building_name(world, reshaped));
    return;
  }
  mode.state = raised ? PresentationState::sketch : PresentationState::viewing;
  const char* made = design.profile ? "revolved the profile into a round tower" : "raised the footprint into a building";
  give_feedback(world, mode, raised ? made : raise ? "design left: no footprint was drawn" : "design left");
}

void toggle_profile(ecs::World& world, PresentationMode& mode) {
  GroundDesign& design = world.singleton<GroundDesign>();
  design.profile = !design.profile;
  give_feedback(world, mode, design.profile ? "design: a side profile, revolved into a round tower (R: a footprint)"
                                            : "design: a footprint, raised into walls (R: a side profile)");
}

}  // namespace sks::dispatch

#pragma once
// The presentation's design mode (issue 20; docs/presentation.md): B goes to a top view of the
// ground under the view's centre (slerped like any camera move), where the pen shapes a new
// footprint with the contour studio's operators (R: a side profile, revolved into a round tower);
// B again raises it into a building, Escape leaves without one, and the camera goes back to the
// viewpoint it came from. What happens to the footprint is the footprint system's
// (systems/building/footprint_design_system.hpp); this only asks for it, through the GroundDesign
// component and a camera-move request.

#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "engine/ecs/world.hpp"

namespace sks::dispatch {

// Canvas pixels are this many metres on the ground in the top view: the 1280x720 canvas shows
// 160 m by 90 m, a block or two.
inline constexpr double design_metres_per_pixel = 0.125;

// The top view that shows the ground around `centre` (world x, z) at `metres_per_pixel`, north up.
CameraPose top_view(glm::dvec2 centre, double metres_per_pixel, float yfov);

// From viewing, sketch or inflation: to the design's top view, nothing selected; with a designed
// building selected, to its footprint's, to shape it again.
void enter_design(ecs::World& world, PresentationMode& mode);
// R: the shape is a side profile revolved into a round tower, or a footprint raised (the default).
void toggle_profile(ecs::World& world, PresentationMode& mode);

// Raises the footprint (if one was drawn) or drops it, and goes back.
void leave_design(ecs::World& world, PresentationMode& mode, bool raise);

}  // namespace sks::dispatch

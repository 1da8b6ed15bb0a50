#pragma once
// The camera pose a frame shows between two ticks (Fiedler's "fix your timestep"): the frame is
// drawn up to one tick behind the simulation, between the poses of the last two ticks, so that
// a camera move looks smooth whatever the display's rate. Drawing only: the World never sees it.

#include "components/presentation_camera.hpp"

namespace sks::render {

// t = 0 gives `before`, t = 1 gives `after`: position and field of view linearly, orientation by
// slerp. Everything but the pose comes from `after`.
PresentationCamera blend_cameras(const PresentationCamera& before, const PresentationCamera& after, double t);

}  // namespace sks::render

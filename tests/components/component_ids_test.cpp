#include "components/component_ids.hpp"

#include <algorithm>
#include <array>

#include <gtest/gtest.h>

#include "components/automatic_layout.hpp"
#include "components/building.hpp"
#include "components/camera_move_request.hpp"
#include "components/contour.hpp"
#include "components/contour_reading.hpp"
#include "components/deformed_mesh.hpp"
#include "components/edit_history.hpp"
#include "components/gesture.hpp"
#include "components/layout_request.hpp"
#include "components/operator_command.hpp"
#include "components/pointer.hpp"
#include "components/posturing_gesture.hpp"
#include "components/presentation_camera.hpp"
#include "components/presentation_mode.hpp"
#include "components/presentation_style.hpp"
#include "components/scene_mesh.hpp"
#include "components/scenery.hpp"
#include "components/selected.hpp"
#include "components/shown_deformation.hpp"
#include "components/site_clock.hpp"
#include "components/skeleton.hpp"
#include "components/skeleton_history.hpp"
#include "components/stroke.hpp"
#include "components/structuring_gesture.hpp"
#include "components/studio_view.hpp"
#include "components/sun.hpp"
#include "components/tool.hpp"
#include "components/viewpoint.hpp"
#include "engine/input/input_frame.hpp"
#include "systems/recognition/gesture_classifier.hpp"

namespace sks {
namespace {

// Each component names its row; InputFrame, in the engine, holds its number itself.
static_assert(input::InputFrame::component_id == component_ids::input_frame);
static_assert(PointerState::component_id == component_ids::pointer_state);
static_assert(KeyboardState::component_id == component_ids::keyboard_state);
static_assert(Stroke::component_id == component_ids::stroke);
static_assert(EditHistory::component_id == component_ids::edit_history);
static_assert(StrokeCapture::component_id == component_ids::stroke_capture);
static_assert(Skeleton::component_id == component_ids::skeleton);
static_assert(Contour::component_id == component_ids::contour);
static_assert(StructuringGesture::component_id == component_ids::structuring_gesture);
static_assert(SkeletonHistory::component_id == component_ids::skeleton_history);
static_assert(StudioView::component_id == component_ids::studio_view);
static_assert(Tool::component_id == component_ids::tool);
static_assert(PosturingGesture::component_id == component_ids::posturing_gesture);
static_assert(GhostContour::component_id == component_ids::ghost_contour);
static_assert(ContourReading::component_id == component_ids::contour_reading);
static_assert(Gesture::component_id == component_ids::gesture);
static_assert(recognition::GestureClassifier::component_id == component_ids::gesture_classifier);
static_assert(DrawingHint::component_id == component_ids::drawing_hint);
static_assert(Building::component_id == component_ids::building);
static_assert(SceneMesh::component_id == component_ids::scene_mesh);
static_assert(Scenery::component_id == component_ids::scenery);
static_assert(Viewpoint::component_id == component_ids::viewpoint);
static_assert(Sun::component_id == component_ids::sun);
static_assert(ShownDeformation::component_id == component_ids::shown_deformation);
static_assert(DeformedMesh::component_id == component_ids::deformed_mesh);
static_assert(PresentationCamera::component_id == component_ids::presentation_camera);
static_assert(Selected::component_id == component_ids::selected);
static_assert(SiteClock::component_id == component_ids::site_clock);
static_assert(AutomaticLayout::component_id == component_ids::automatic_layout);
static_assert(PresentationStyle::component_id == component_ids::presentation_style);
static_assert(PresentationMode::component_id == component_ids::presentation_mode);
static_assert(OperatorCommand::component_id == component_ids::operator_command);
static_assert(CameraMoveRequest::component_id == component_ids::camera_move_request);
static_assert(LayoutRequest::component_id == component_ids::layout_request);

constexpr std::array all_ids = {
    component_ids::input_frame,
    component_ids::pointer_state,
    component_ids::keyboard_state,
    component_ids::stroke,
    component_ids::edit_history,
    component_ids::stroke_capture,
    component_ids::skeleton,
    component_ids::contour,
    component_ids::structuring_gesture,
    component_ids::skeleton_history,
    component_ids::studio_view,
    component_ids::tool,
    component_ids::posturing_gesture,
    component_ids::ghost_contour,
    component_ids::contour_reading,
    component_ids::gesture,
    component_ids::gesture_classifier,
    component_ids::drawing_hint,
    component_ids::building,
    component_ids::scene_mesh,
    component_ids::scenery,
    component_ids::viewpoint,
    component_ids::sun,
    component_ids::shown_deformation,
    component_ids::deformed_mesh,
    component_ids::presentation_camera,
    component_ids::selected,
    component_ids::site_clock,
    component_ids::automatic_layout,
    component_ids::presentation_style,
    component_ids::presentation_mode,
    component_ids::operator_command,
    component_ids::camera_move_request,
    component_ids::layout_request,
};

TEST(ComponentIds, NoTwoComponentsShareAnId) {
  std::array sorted = all_ids;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
}

}  // namespace
}  // namespace sks

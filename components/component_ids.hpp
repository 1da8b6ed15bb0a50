#pragma once
// Every component's id, in one table. An id is written into journals (each tick's hash has one
// part a component, named by its id), so an id never changes and is never given to another
// component: add a row, never edit one. Each component's `component_id` names its row here;
// InputFrame's is in the engine (which includes nothing above it) and is checked against its row
// by tests/components/component_ids_test.cpp, which also checks that no two rows share an id.
// Ranges: 16-19 input, 20-29 drawing, 30-39 studio, 40-49 recognition, 50-79 presentation.

#include <cstdint>

namespace sks::component_ids {

inline constexpr std::uint16_t input_frame = 16;  // InputFrame, engine/input/input_frame.hpp
inline constexpr std::uint16_t pointer_state = 17;  // PointerState, components/pointer.hpp
inline constexpr std::uint16_t keyboard_state = 18;  // KeyboardState, components/pointer.hpp
inline constexpr std::uint16_t stroke = 20;  // Stroke, components/stroke.hpp
inline constexpr std::uint16_t edit_history = 21;  // EditHistory, components/edit_history.hpp
inline constexpr std::uint16_t stroke_capture = 22;  // StrokeCapture, components/edit_history.hpp
inline constexpr std::uint16_t skeleton = 30;  // Skeleton, components/skeleton.hpp
inline constexpr std::uint16_t contour = 31;  // Contour, components/contour.hpp
inline constexpr std::uint16_t structuring_gesture = 32;  // StructuringGesture, components/structuring_gesture.hpp
inline constexpr std::uint16_t skeleton_history = 33;  // SkeletonHistory, components/skeleton_history.hpp
inline constexpr std::uint16_t studio_view = 34;  // StudioView, components/studio_view.hpp
inline constexpr std::uint16_t tool = 35;  // Tool, components/tool.hpp
inline constexpr std::uint16_t posturing_gesture = 36;  // PosturingGesture, components/posturing_gesture.hpp
inline constexpr std::uint16_t ghost_contour = 37;  // GhostContour, components/posturing_gesture.hpp
inline constexpr std::uint16_t contour_reading = 38;  // ContourReading, components/contour_reading.hpp
inline constexpr std::uint16_t gesture = 40;  // Gesture, components/gesture.hpp
inline constexpr std::uint16_t gesture_classifier = 41;  // GestureClassifier, systems/recognition/gesture_classifier.hpp
inline constexpr std::uint16_t drawing_hint = 42;  // DrawingHint, components/gesture.hpp
inline constexpr std::uint16_t building = 50;  // Building, components/building.hpp
inline constexpr std::uint16_t scene_mesh = 51;  // SceneMesh, components/scene_mesh.hpp
inline constexpr std::uint16_t scenery = 52;  // Scenery, components/scenery.hpp
inline constexpr std::uint16_t viewpoint = 53;  // Viewpoint, components/viewpoint.hpp
inline constexpr std::uint16_t sun = 54;  // Sun, components/sun.hpp
inline constexpr std::uint16_t shown_deformation = 55;  // ShownDeformation, components/shown_deformation.hpp
inline constexpr std::uint16_t deformed_mesh = 56;  // DeformedMesh, components/deformed_mesh.hpp
inline constexpr std::uint16_t presentation_camera = 57;  // PresentationCamera, components/presentation_camera.hpp
inline constexpr std::uint16_t selected = 58;  // Selected, components/selected.hpp
inline constexpr std::uint16_t site_clock = 59;  // SiteClock, components/site_clock.hpp
inline constexpr std::uint16_t automatic_layout = 60;  // AutomaticLayout, components/automatic_layout.hpp
inline constexpr std::uint16_t presentation_style = 61;  // PresentationStyle, components/presentation_style.hpp
inline constexpr std::uint16_t presentation_mode = 70;  // PresentationMode, components/presentation_mode.hpp
inline constexpr std::uint16_t operator_command = 71;  // OperatorCommand, components/operator_command.hpp
inline constexpr std::uint16_t camera_move_request = 72;  // CameraMoveRequest, components/camera_move_request.hpp
inline constexpr std::uint16_t layout_request = 73;  // LayoutRequest, components/layout_request.hpp
inline constexpr std::uint16_t ground_design = 74;  // GroundDesign, components/ground_design.hpp
inline constexpr std::uint16_t drawn_building = 75;  // DrawnBuilding, components/drawn_building.hpp

}  // namespace sks::component_ids

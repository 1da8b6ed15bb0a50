#pragma once
// Viewpoints for a scene without cameras (most real files have none): an overview from above a
// corner and one from each side, each placed so that the buildings' bounding box fills the view
// with a tenth to spare. Sides follow glTF's convention that an asset's front faces +z.

#include <vector>

#include "components/viewpoint.hpp"
#include "game/presentation/scene/presentation_scene.hpp"

namespace sks::game {

// Marks a viewpoint that no camera node of the file stands for.
inline constexpr std::uint32_t framed_viewpoint_node = UINT32_MAX;

// "overview", "front", "right", "back", "left", `order` 0 to 4, perspective, framed on the
// scene's buildings (its scenery where it has none); empty when there is no vertex at all. Only
// + - * / sqrt and portable sin/cos, so a presentation that starts from them replays the same
// everywhere.
std::vector<Viewpoint> framing_viewpoints(const PresentationScene& scene);

}  // namespace sks::game

#pragma once
// What a presenter should be told about a scene before presenting it, beyond the file's own
// faults: that it has nothing to present (no nodes, none shown, no meshes), nothing to select
// or deform (no buildings, only scenery), or a camera that sees none of the site. Each line names
// the file and, where there is one, the node.

#include <string>
#include <vector>

#include "game/presentation/scene/presentation_scene.hpp"

namespace sks::game {

std::vector<std::string> scene_notices(const PresentationScene& scene, const std::string& file);

// The file's warnings (PresentationScene::warnings), then the notices, each on stderr as
// "warning: ...". Returns the notices, for a window to show.
std::vector<std::string> print_scene_warnings(const PresentationScene& scene, const std::string& file);

}  // namespace sks::game

#pragma once
// A presentation site read from glTF (docs/scene-format.md): mesh nodes become buildings or
// scenery, camera nodes the walkthrough's viewpoints in document order (a scene without cameras
// gets viewpoints framed on its buildings, game/presentation/scene/auto_framing.hpp), the first directional
// KHR_lights_punctual light the sun (a default sun without one). Saving writes each building's
// importance and deformation back into the same glTF, adds the buildings designed on the ground,
// and leaves everything else as it was.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "components/building.hpp"
#include "components/scene_mesh.hpp"
#include "components/scenery.hpp"
#include "components/sun.hpp"
#include "components/viewpoint.hpp"
#include "engine/gltf/gltf_scene.hpp"
#include "engine/gltf/mesh_adder.hpp"
#include "game/presentation/scene/drawn_extras.hpp"
#include "game/presentation/scene/site_settings.hpp"

namespace sks::game {

struct SceneBuilding {
  Building building;
  SceneMesh mesh;
  std::string extras_json;  // the node's extras as loaded, so that saving keeps foreign members
  std::optional<DrawnShape> drawn;  // what it was drawn as (`site add`, design mode), if it says
};

struct SceneScenery {
  Scenery scenery;
  SceneMesh mesh;
};

// A building the presenter designed on the ground (issue 20), which no file holds yet: saving
// adds it as a mesh node, its extras from drawn_extras.hpp. Or a building of the file whose
// footprint was shaped again: saving gives its node the new mesh, and `mesh.extras_json` the
// node's extras with the new `drawn`.
struct DesignedBuilding {
  gltf::AddedMesh mesh;
  std::optional<std::uint32_t> replaces_node;
};

struct PresentationScene {
  std::size_t file_node_count = 0;
  std::size_t shown_node_count = 0;      // the nodes of the shown scene
  std::size_t file_light_count = 0;
  std::vector<SceneBuilding> buildings;  // by node index
  std::vector<SceneScenery> scenery;     // by node index
  std::vector<DesignedBuilding> designed;  // in the order they were designed (none when loaded)
  std::vector<Viewpoint> viewpoints;     // by node index, `order` 0, 1, ...; framed ones without cameras
  Sun sun;
  std::optional<SiteLocation> site;      // where on Earth, when the scene says
  std::vector<std::string> warnings;     // what the file asks for that is drawn without (gltf::Scene::warnings)

  std::size_t triangle_count() const;  // drawn: each node's mesh where it is placed
};

// True when a mesh node without a `role` is scenery by its name: a word of it (split at anything
// but letters and digits, trailing digits dropped, any case) is one of ground, terrain, plane,
// grass, lawn, garden, tree(s), plant(s), bush, hedge, water, pond, lake, river, pool, road,
// street, path, court(s), tennis, playground, fence.
bool is_scenery_name(const std::string& name);

PresentationScene make_presentation_scene(const gltf::Scene& scene, const std::string& file);
PresentationScene load_presentation_scene(const std::filesystem::path& path);

// Writes the buildings' importance and deformation into `target` (which may be `source`, the file
// the scene was loaded from) by temporary file and rename, with the designed buildings added as
// nodes after the file's. Throws GltfError before writing anything when `source` no longer has
// the nodes it had when loaded (saved over since: its designed buildings would be added twice).
void save_presentation_scene(const PresentationScene& scene, const std::filesystem::path& source,
                             const std::filesystem::path& target);

// "27 nodes, 16 buildings, 9 scenery, 3 cameras, 1 light (the sun), 23456 triangles", and
// "(1200 in 4 shapes)" after the triangles when nodes share meshes.
std::string scene_summary(const PresentationScene& scene);

}  // namespace sks::game

// `site add`: a shape drawn in the studio made a building of a site (issue 20): a footprint raised
// to a height, or a side profile revolved into a round tower, saved into the site's glTF as a mesh
// node whose extras hold the studio document it came from, so the building can be shaped again.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "engine/gltf/mesh_adder.hpp"
#include "engine/gltf/scene_files.hpp"
#include "game/commands/commands.hpp"
#include "game/presentation/scene/drawn_extras.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "systems/building/raised_mesh.hpp"
#include "systems/studio/contour_document.hpp"

namespace sks::game {

namespace {

// The site's mean importance, rounded: a new building counts as much as a typical one.
int mean_importance(const PresentationScene& site) {
  if (site.buildings.empty()) return 5;
  double sum = 0.0;
  for (const SceneBuilding& b : site.buildings) sum += b.building.importance;
  return static_cast<int>(std::lround(sum / static_cast<double>(site.buildings.size())));
}

}  // namespace

int run_site_add(const SiteAddOptions& options) {
  gltf::check_save_target(options.out_path);
  const PresentationScene site = load_presentation_scene(options.site_path);
  const contour::ContourDocument shape = contour::open_document(options.shape_path);
  const int importance = options.importance ? *options.importance : mean_importance(site);
  building::RaisedMesh raised;
  try {
    raised = options.profile ? building::revolve_profile(shape.contour, options.metres_per_pixel)
                             : building::raise_footprint(shape.contour, options.metres_per_pixel, options.height);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(options.shape_path + ": " + e.what());
  }
  gltf::AddedMesh mesh;
  mesh.name = std::filesystem::path(options.shape_path).stem().string();
  mesh.positions = std::move(raised.positions);
  mesh.normals = std::move(raised.normals);
  mesh.indices = std::move(raised.indices);
  mesh.translation = {options.x, 0.0, options.z};
  mesh.base_color = building::raised_building_colour;
  std::optional<double> height;
  if (!options.profile) height = options.height;
  mesh.extras_json = drawn_building_extras({options.profile, options.metres_per_pixel, height, shape.skeleton, raised.centre_pixels},
                                           static_cast<std::uint8_t>(importance), {});
  const std::uint32_t node = gltf::add_mesh_node(options.site_path, options.out_path, mesh);
  // What was saved must open again: read back, it is the site with one more building.
  const PresentationScene saved = load_presentation_scene(options.out_path);
  const double area = building::footprint_area(shape.contour) * options.metres_per_pixel * options.metres_per_pixel;
  std::printf("site add: '%s' (%s, %zu triangles, %.0f m2 %s) is node %u of %s, at x %.1f z %.1f, importance %d; %s\n",
              mesh.name.c_str(), options.profile ? "a round tower" : "raised", mesh.indices.size() / 3, area,
              options.profile ? "of profile" : "of footprint", node, options.out_path.c_str(), options.x, options.z, importance,
              scene_summary(saved).c_str());
  return 0;
}

}  // namespace sks::game

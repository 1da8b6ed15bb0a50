#include "game/presentation/scene/presentation_scene.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include <glm/gtc/quaternion.hpp>

#include "engine/core/vertex_normals.hpp"
#include "engine/gltf/extras_writer.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/gltf_loader.hpp"
#include "engine/gltf/scene_files.hpp"
#include "game/presentation/scene/auto_framing.hpp"
#include "game/presentation/scene/building_settings.hpp"
#include "game/presentation/scene/scene_materials.hpp"

namespace sks::game {

namespace {

constexpr std::array<const char*, 25> scenery_words{
    "ground", "terrain", "plane", "grass", "lawn",  "garden", "tree",  "trees", "plant", "plants", "bush", "hedge",
    "water",  "pond",    "lake",  "river", "pool",  "road",   "street", "path", "court", "courts", "tennis", "playground", "fence"};

std::string node_pointer(std::uint32_t i) { return "/nodes/" + std::to_string(i); }

// One shape for each of the file's triangle meshes, however many nodes place it.
class SceneShapes {
 public:
  explicit SceneShapes(const SceneMaterials& materials) : materials_(materials) {}

  SceneMesh placed(const gltf::Node& node) {
    auto found = shapes_.find(node.mesh.get());
    if (found == shapes_.end()) {
      MeshShape made;
      made.positions = node.mesh->positions;
      made.uvs = node.mesh->uvs;
      made.indices = node.mesh->indices;
      made.normals = vertex_normals(made.positions, made.indices);
      made.parts = materials_.parts(node.mesh->parts);
      found = shapes_.emplace(node.mesh.get(), SharedShape(std::make_shared<const MeshShape>(std::move(made)))).first;
    }
    return place_shape(found->second, glm::mat4(node.world));
  }

 private:
  const SceneMaterials& materials_;
  std::map<const gltf::TriangleMesh*, SharedShape> shapes_;
};

// The node's rotation without its scale; refused when it cannot be a camera's or light's frame.
glm::dquat rotation_of(const gltf::Node& node, const std::string& file) {
  glm::dmat3 r(node.world);
  for (int c = 0; c < 3; ++c) {
    const double length = glm::length(r[c]);
    if (!(length > 1e-9)) gltf::fail(file, node_pointer(node.index), "a camera or light with a zero scale has no direction");
    r[c] /= length;
  }
  if (glm::determinant(r) < 0.0) gltf::fail(file, node_pointer(node.index), "a camera or light may not be mirrored");
  return glm::normalize(glm::quat_cast(r));
}

Viewpoint to_viewpoint(const gltf::Node& node, std::uint32_t order, const std::string& file) {
  const gltf::Camera& c = *node.camera;
  Viewpoint v;
  v.order = order;
  v.node = node.index;
  v.name = node.name;
  v.position = glm::vec3(node.world[3]);
  v.orientation = glm::quat(rotation_of(node, file));
  v.orthographic = c.orthographic;
  v.yfov = static_cast<float>(c.yfov);
  v.aspect_ratio = static_cast<float>(c.aspect_ratio);
  v.xmag = static_cast<float>(c.xmag);
  v.ymag = static_cast<float>(c.ymag);
  v.znear = static_cast<float>(c.znear);
  v.zfar = static_cast<float>(c.zfar);
  return v;
}

}  // namespace

bool is_scenery_name(const std::string& name) {
  std::string word;
  auto matches = [&] {
    while (!word.empty() && std::isdigit(static_cast<unsigned char>(word.back()))) word.pop_back();
    for (const char* w : scenery_words)
      if (word == w) return true;
    return false;
  };
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      if (matches()) return true;
      word.clear();
    }
  }
  return matches();
}

std::size_t PresentationScene::triangle_count() const {
  std::size_t n = 0;
  for (const SceneBuilding& b : buildings) n += b.mesh.triangle_count();
  for (const SceneScenery& s : scenery) n += s.mesh.triangle_count();
  return n;
}

PresentationScene make_presentation_scene(const gltf::Scene& scene, const std::string& file) {
  PresentationScene out;
  const SceneMaterials materials(scene, file);
  SceneShapes shapes(materials);
  out.warnings = scene.warnings;
  out.file_node_count = scene.file_node_count;
  out.shown_node_count = scene.nodes.size();
  out.file_light_count = scene.file_light_count;
  for (const gltf::Node& node : scene.nodes) {
    const BuildingSettings settings = read_building_settings(node.extras_json, node_pointer(node.index), file);
    if (node.mesh) {
      // Instances (EXT_mesh_gpu_instancing) share one node, whose extras could hold one
      // building's settings only: they are scenery, as the trees and lamps they are exported for.
      const NodeRole role = node.instance > 0 ? NodeRole::scenery
                            : settings.role   ? *settings.role
                            : settings.present || !is_scenery_name(node.name) ? NodeRole::building
                                                                              : NodeRole::scenery;
      if (role == NodeRole::building) {
        SceneBuilding b;
        b.building.node = node.index;
        b.building.name = node.name;
        b.building.importance = settings.importance;
        b.building.deformation = settings.deformation;
        b.mesh = shapes.placed(node);
        b.extras_json = node.extras_json;
        b.drawn = settings.drawn;
        out.buildings.push_back(std::move(b));
      } else {
        out.scenery.push_back(SceneScenery{Scenery{node.index, node.name}, shapes.placed(node)});
      }
    }
    if (node.camera) out.viewpoints.push_back(to_viewpoint(node, static_cast<std::uint32_t>(out.viewpoints.size()), file));
    if (node.light && node.light->type == gltf::Light::Type::directional && !out.sun.from_file) {
      out.sun.direction = glm::vec3(rotation_of(node, file) * glm::dvec3(0.0, 0.0, -1.0));  // lights shine down local -z
      out.sun.color = glm::vec3(node.light->color);
      out.sun.intensity = static_cast<float>(node.light->intensity);
      out.sun.from_file = true;
      out.sun.node = node.index;
    }
  }
  if (out.viewpoints.empty()) out.viewpoints = framing_viewpoints(out);
  out.site = read_site_location(scene.extras_json, scene.extras_pointer, file);
  return out;
}

PresentationScene load_presentation_scene(const std::filesystem::path& path) {
  return make_presentation_scene(gltf::load_gltf(path), path.string());
}

namespace {

const DesignedBuilding* replacement_of(const PresentationScene& scene, std::uint32_t node) {
  for (const DesignedBuilding& d : scene.designed)
    if (d.replaces_node == node) return &d;
  return nullptr;
}

// The file's bytes with the designed buildings in: new ones as nodes after the file's, shaped
// again ones as their nodes' new meshes.
std::vector<std::uint8_t> with_designed(const PresentationScene& scene, const std::filesystem::path& source) {
  std::vector<std::uint8_t> bytes = gltf::read_scene_file(source);
  std::size_t added = 0;
  for (const DesignedBuilding& d : scene.designed) {
    if (d.replaces_node) {
      bytes = gltf::with_mesh_replaced(bytes, source.string(), *d.replaces_node, d.mesh).bytes;
      continue;
    }
    gltf::AddedNode node = gltf::with_mesh_node(bytes, source.string(), d.mesh);
    if (node.node != scene.file_node_count + added)
      gltf::fail(source.string(), "/nodes",
                 std::to_string(node.node - added) + " nodes, " + std::to_string(scene.file_node_count) +
                     " when it was opened (saved over since?): its designed buildings would be added twice; save to another file");
    bytes = std::move(node.bytes);
    ++added;
  }
  return bytes;
}

}  // namespace

void save_presentation_scene(const PresentationScene& scene, const std::filesystem::path& source,
                             const std::filesystem::path& target) {
  // Only what the presenter changed is written: an untouched building keeps its node as it was,
  // without a block of ours added to it.
  std::vector<gltf::ExtrasEdit> edits;
  for (const SceneBuilding& b : scene.buildings) {
    const Building& now = b.building;
    if (const DesignedBuilding* reshaped = replacement_of(scene, now.node)) {
      edits.push_back({now.node, "sketchstage", building_settings_json(reshaped->mesh.extras_json, now.importance, now.deformation)});
      continue;
    }
    const BuildingSettings loaded = read_building_settings(b.extras_json, node_pointer(now.node), source.string());
    if (loaded.importance == now.importance && loaded.deformation == now.deformation) continue;
    edits.push_back({now.node, "sketchstage", building_settings_json(b.extras_json, now.importance, now.deformation)});
  }
  if (scene.designed.empty()) gltf::write_extras(source, target, edits);
  else gltf::write_extras(source, with_designed(scene, source), target, edits);
}

namespace {

// "3 cameras", or "0 cameras (5 viewpoints framed: overview, front, right, back, left)".
std::string cameras(const PresentationScene& scene) {
  std::size_t from_file = 0;
  std::string framed;
  for (const Viewpoint& v : scene.viewpoints) {
    if (v.node != framed_viewpoint_node) ++from_file;
    else framed += (framed.empty() ? "" : ", ") + v.name;
  }
  std::string text = std::to_string(from_file) + (from_file == 1 ? " camera" : " cameras");
  if (!framed.empty()) text += " (" + std::to_string(scene.viewpoints.size() - from_file) + " viewpoints framed: " + framed + ")";
  return text;
}

// ", at 48.85 N 2.35 E (UTC+2, north 0 degrees)", or nothing without a site.
std::string site_text(const PresentationScene& scene) {
  if (!scene.site) return "";
  const SiteLocation& s = *scene.site;
  char text[128];
  std::snprintf(text, sizeof text, ", at %.4g %s %.4g %s (UTC%+g, north %g degrees)", std::abs(s.latitude_deg),
                s.latitude_deg < 0.0 ? "S" : "N", std::abs(s.longitude_deg), s.longitude_deg < 0.0 ? "W" : "E",
                s.utc_offset_hours, s.north_deg);
  return text;
}

// " (1200 in 4 shapes)" when nodes share meshes, or nothing.
std::string shapes_text(const PresentationScene& scene) {
  std::set<const MeshShape*> shapes;
  std::size_t read = 0;  // each shape's triangles once
  const auto count = [&](const SceneMesh& mesh) {
    if (shapes.insert(mesh.shape.get()).second) read += mesh.triangle_count();
  };
  for (const SceneBuilding& b : scene.buildings) count(b.mesh);
  for (const SceneScenery& s : scene.scenery) count(s.mesh);
  if (read == scene.triangle_count()) return "";
  return " (" + std::to_string(read) + " in " + std::to_string(shapes.size()) + (shapes.size() == 1 ? " shape)" : " shapes)");
}

}  // namespace

std::string scene_summary(const PresentationScene& scene) {
  auto count = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
  return count(scene.file_node_count, "node", "nodes") + ", " + count(scene.buildings.size(), "building", "buildings") + ", " +
         std::to_string(scene.scenery.size()) + " scenery, " + cameras(scene) + ", " +
         count(scene.file_light_count, "light", "lights") + (scene.sun.from_file ? " (sun from the file)" : " (default sun)") + ", " +
         count(scene.triangle_count(), "triangle", "triangles") + shapes_text(scene) + site_text(scene);
}

}  // namespace sks::game

#include "engine/gltf/scene_reader.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include <glm/common.hpp>

#include "engine/gltf/accessor_reader.hpp"
#include "engine/gltf/data_use.hpp"
#include "engine/gltf/file_checks.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/json_span.hpp"
#include "engine/gltf/material_reader.hpp"
#include "engine/gltf/mesh_instancing.hpp"
#include "engine/gltf/node_graph.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;

// Enough for any site; a file claiming more is refused before it can exhaust memory: distinct
// triangles read, mesh nodes placed (each an entity) and triangles drawn.
constexpr std::size_t max_triangles = std::size_t{1} << 25;
constexpr std::size_t max_mesh_nodes = std::size_t{1} << 22;
constexpr std::size_t max_drawn_triangles = std::size_t{1} << 31;

std::string pointer(const char* array, std::size_t i) { return std::string("/") + array + "/" + std::to_string(i); }

// Triangles of one primitive as index triples into `positions`.
void triangulate(int mode, const std::vector<std::uint32_t>& in, std::vector<std::uint32_t>& out, const std::string& where,
                 const std::string& file) {
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (in.size() % 3 != 0) fail(file, where, std::to_string(in.size()) + " vertices do not make whole triangles");
    out = in;
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (std::size_t i = 2; i < in.size(); ++i) {
      const bool odd = i % 2 == 1;  // every other triangle is flipped to keep one winding
      out.insert(out.end(), {in[i - 2], odd ? in[i] : in[i - 1], odd ? in[i - 1] : in[i]});
    }
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (std::size_t i = 2; i < in.size(); ++i) out.insert(out.end(), {in[0], in[i - 1], in[i]});
  }
}

// Consecutive primitives with the same material share one part.
void add_part(TriangleMesh& mesh, std::uint32_t first_index, std::int32_t material) {
  const auto count = static_cast<std::uint32_t>(mesh.indices.size()) - first_index;
  if (count == 0) return;
  if (!mesh.parts.empty() && mesh.parts.back().material == material) mesh.parts.back().index_count += count;
  else mesh.parts.push_back({first_index, count, material});
}

TriangleMesh read_mesh(const tinygltf::Model& model, int mesh_index, bool mirrored, std::size_t& triangles, const std::string& file) {
  const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(mesh_index)];
  const std::string mp = pointer("meshes", static_cast<std::size_t>(mesh_index));
  TriangleMesh out;
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    const tinygltf::Primitive& prim = mesh.primitives[p];
    const std::string pp = mp + "/primitives/" + std::to_string(p);
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN) fail(file, pp + "/mode", "unknown mode " + std::to_string(mode));
    if (prim.material >= 0 && static_cast<std::size_t>(prim.material) >= model.materials.size())
      fail(file, pp + "/material", "material " + std::to_string(prim.material) + " does not exist");
    const auto position = prim.attributes.find("POSITION");
    // Points and lines are not part of a building's surface; a primitive without positions is drawn as nothing.
    if (mode < TINYGLTF_MODE_TRIANGLES || position == prim.attributes.end()) continue;
    const std::vector<glm::vec3> local = read_positions(model, position->second, pp + "/attributes/POSITION", file);
    std::vector<std::uint32_t> order;
    if (prim.indices >= 0) {
      order = read_indices(model, prim.indices, local.size(), pp + "/indices", file);
    } else {
      order.resize(local.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
    }
    std::vector<std::uint32_t> tris;
    triangulate(mode, order, tris, pp, file);
    triangles += tris.size() / 3;
    if (triangles > max_triangles) fail(file, pp, "the scene has more than " + std::to_string(max_triangles) + " triangles");
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    for (const glm::vec3& v : local) {
      out.lo = glm::min(out.lo, v);
      out.hi = glm::max(out.hi, v);
    }
    out.positions.insert(out.positions.end(), local.begin(), local.end());
    // Texture coordinates are all or none for a mesh: a primitive without them gets (0, 0).
    const auto texcoord = prim.attributes.find("TEXCOORD_0");
    if (texcoord != prim.attributes.end()) {
      out.uvs.resize(base, glm::vec2(0.0f));
      const std::vector<glm::vec2> uvs = read_texcoords(model, texcoord->second, local.size(), pp + "/attributes/TEXCOORD_0", file);
      out.uvs.insert(out.uvs.end(), uvs.begin(), uvs.end());
    } else if (!out.uvs.empty()) {
      out.uvs.resize(out.positions.size(), glm::vec2(0.0f));
    }
    const auto first_index = static_cast<std::uint32_t>(out.indices.size());
    for (std::size_t t = 0; t < tris.size(); t += 3)
      out.indices.insert(out.indices.end(), {base + tris[t], base + tris[t + (mirrored ? 2 : 1)], base + tris[t + (mirrored ? 1 : 2)]});
    add_part(out, first_index, prim.material);
  }
  if (!out.uvs.empty()) out.uvs.resize(out.positions.size(), glm::vec2(0.0f));
  return out;
}

// The meshes of the file as the scene's nodes place them, each read once per winding.
class MeshCache {
 public:
  MeshCache(const tinygltf::Model& model, const std::string& file) : model_(model), file_(file) {}

  // Mesh `mesh_index` placed by `world`, checked to stay finite there.
  std::shared_ptr<const TriangleMesh> placed(int mesh_index, const glm::dmat4& world, const std::string& node_pointer) {
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
    std::shared_ptr<const TriangleMesh>& mesh = meshes_[{mesh_index, mirrored}];
    if (mesh == nullptr) mesh = std::make_shared<const TriangleMesh>(read_mesh(model_, mesh_index, mirrored, read_triangles_, file_));
    if (++placed_nodes_ > max_mesh_nodes)
      fail(file_, node_pointer, "the scene places meshes at more than " + std::to_string(max_mesh_nodes) + " nodes and instances");
    drawn_triangles_ += mesh->indices.size() / 3;
    if (drawn_triangles_ > max_drawn_triangles)
      fail(file_, node_pointer, "the scene draws more than " + std::to_string(max_drawn_triangles) + " triangles");
    check_finite_in_world(*mesh, world, mesh_index, node_pointer);
    return mesh;
  }

 private:
  // The mesh's box corners bound every vertex's place under an affine map.
  void check_finite_in_world(const TriangleMesh& mesh, const glm::dmat4& world, int mesh_index, const std::string& node_pointer) const {
    if (mesh.positions.empty()) return;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner(c & 1 ? mesh.hi.x : mesh.lo.x, c & 2 ? mesh.hi.y : mesh.lo.y, c & 4 ? mesh.hi.z : mesh.lo.z);
      const glm::dvec3 w(world * glm::dvec4(corner, 1.0));
      for (int k = 0; k < 3; ++k)
        if (!(std::abs(w[k]) <= std::numeric_limits<float>::max()))
          fail(file_, node_pointer, "places mesh " + std::to_string(mesh_index) + " where its positions are not finite");
    }
  }

  const tinygltf::Model& model_;
  const std::string& file_;
  std::map<std::pair<int, bool>, std::shared_ptr<const TriangleMesh>> meshes_;
  std::size_t read_triangles_ = 0;
  std::size_t placed_nodes_ = 0;
  std::size_t drawn_triangles_ = 0;
};

Camera read_camera(const tinygltf::Camera& c, std::size_t index, const std::string& file) {
  const std::string cp = pointer("cameras", index);
  Camera out;
  if (c.type == "perspective") {
    const tinygltf::PerspectiveCamera& p = c.perspective;
    if (!(p.yfov > 0.0 && std::isfinite(p.yfov))) fail(file, cp + "/perspective/yfov", "must be above 0");
    if (!(p.znear > 0.0 && std::isfinite(p.znear))) fail(file, cp + "/perspective/znear", "must be above 0");
    if (!(p.zfar == 0.0 || (p.zfar > p.znear && std::isfinite(p.zfar)))) fail(file, cp + "/perspective/zfar", "must be above znear");
    if (!(p.aspectRatio >= 0.0 && std::isfinite(p.aspectRatio))) fail(file, cp + "/perspective/aspectRatio", "must be above 0");
    out.yfov = p.yfov;
    out.aspect_ratio = p.aspectRatio;
    out.znear = p.znear;
    out.zfar = p.zfar;
  } else if (c.type == "orthographic") {
    const tinygltf::OrthographicCamera& o = c.orthographic;
    if (!(o.xmag != 0.0 && std::isfinite(o.xmag) && o.ymag != 0.0 && std::isfinite(o.ymag)))
      fail(file, cp + "/orthographic", "xmag and ymag must be finite and not zero");
    if (!(o.znear >= 0.0 && o.zfar > o.znear && std::isfinite(o.zfar))) fail(file, cp + "/orthographic/zfar", "must be above znear");
    out.orthographic = true;
    out.xmag = std::abs(o.xmag);
    out.ymag = std::abs(o.ymag);
    out.znear = o.znear;
    out.zfar = o.zfar;
  } else {
    fail(file, cp + "/type", "must be perspective or orthographic");
  }
  return out;
}

const json* find_path(const json& object, std::initializer_list<const char*> keys) {
  const json* at = &object;
  for (const char* key : keys) {
    if (!at->is_object()) return nullptr;
    const auto it = at->find(key);
    if (it == at->end()) return nullptr;
    at = &*it;
  }
  return at;
}

std::vector<Light> read_lights(const json& root, const std::string& file) {
  std::vector<Light> lights;
  const json* list = find_path(root, {"extensions", "KHR_lights_punctual", "lights"});
  if (list == nullptr) return lights;
  const std::string lp = "/extensions/KHR_lights_punctual/lights";
  if (!list->is_array()) fail(file, lp, "must be an array");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const json& l = (*list)[i];
    const std::string at = lp + "/" + std::to_string(i);
    if (!l.is_object()) fail(file, at, "must be an object");
    Light light;
    const json* type = find_path(l, {"type"});
    if (type == nullptr || !type->is_string()) fail(file, at + "/type", "missing or not a string");
    const auto& t = type->get_ref<const std::string&>();
    if (t == "directional") light.type = Light::Type::directional;
    else if (t == "point") light.type = Light::Type::point;
    else if (t == "spot") light.type = Light::Type::spot;
    else fail(file, at + "/type", "must be directional, point or spot");
    if (const json* color = find_path(l, {"color"})) {
      if (!color->is_array() || color->size() != 3) fail(file, at + "/color", "must be 3 numbers");
      for (int c = 0; c < 3; ++c) {
        const json& v = (*color)[static_cast<std::size_t>(c)];
        if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0)) fail(file, at + "/color", "numbers must be 0 to 1");
        light.color[c] = v.get<double>();
      }
    }
    if (const json* intensity = find_path(l, {"intensity"})) {
      if (!intensity->is_number() || !(intensity->get<double>() >= 0.0 && std::isfinite(intensity->get<double>())))
        fail(file, at + "/intensity", "must be a number of at least 0");
      light.intensity = intensity->get<double>();
    }
    lights.push_back(light);
  }
  return lights;
}

// Member `key` of the value at `object` as the file writes it (its key order and numbers kept,
// for a save to keep what it does not change); empty when there is none.
std::string as_written(std::string_view text, std::optional<JsonSpan> object, const char* key) {
  const std::optional<JsonSpan> value = object ? find_member(text, *object, key) : std::nullopt;
  return value ? std::string(text.substr(value->begin, value->end - value->begin)) : std::string();
}

// The items of the document's array `array`, as spans of the text.
std::vector<JsonSpan> items_as_written(std::string_view text, const char* array) {
  const std::optional<JsonSpan> list = find_member(text, document_span(text), array);
  return list ? array_elements(text, *list) : std::vector<JsonSpan>{};
}

std::optional<JsonSpan> item(const std::vector<JsonSpan>& items, std::size_t i) {
  return i < items.size() ? std::optional<JsonSpan>(items[i]) : std::nullopt;
}

}  // namespace

void read_scene(const tinygltf::Model& model, const json& root, std::string_view text, const DataUse& use, const std::string& file,
                Scene& out) {
  check_file(model, use, file, out.warnings);
  for (std::size_t c = 0; c < model.cameras.size(); ++c) read_camera(model.cameras[c], c, file);
  const std::vector<Light> lights = read_lights(root, file);
  const json* json_nodes = find_path(root, {"nodes"});
  const std::vector<JsonSpan> nodes_as_written = items_as_written(text, "nodes");

  out.materials = read_materials(model, root, file, out.warnings);
  out.file_node_count = model.nodes.size();
  out.file_light_count = lights.size();
  MeshCache meshes(model, file);
  for (const PlacedNode& placed : place_scene_nodes(model, scene_roots(model, file), file)) {
    const auto i = static_cast<std::size_t>(placed.index);
    const tinygltf::Node& n = model.nodes[i];
    const std::string np = pointer("nodes", i);
    Node node;
    node.index = static_cast<std::uint32_t>(i);
    node.name = n.name;
    node.world = placed.world;
    const json* json_node = json_nodes != nullptr && json_nodes->is_array() && i < json_nodes->size() ? &(*json_nodes)[i] : nullptr;
    const std::optional<std::vector<glm::dmat4>> instances =
        json_node != nullptr ? instance_transforms(model, *json_node, np, file) : std::nullopt;
    std::vector<Node> more_instances;
    if (n.mesh >= 0) {
      if (static_cast<std::size_t>(n.mesh) >= model.meshes.size()) fail(file, np + "/mesh", "mesh " + std::to_string(n.mesh) + " does not exist");
      if (!instances) {
        node.mesh = meshes.placed(n.mesh, placed.world, np);
      } else {
        // The mesh is drawn at each instance, not at the node itself (EXT_mesh_gpu_instancing).
        for (std::size_t k = 0; k < instances->size(); ++k) {
          Node& instance = k == 0 ? node : more_instances.emplace_back();
          instance.index = node.index;
          instance.name = node.name;
          instance.instance = static_cast<std::uint32_t>(k + 1);
          instance.world = placed.world * (*instances)[k];
          instance.mesh = meshes.placed(n.mesh, instance.world, np + "/extensions/EXT_mesh_gpu_instancing");
        }
      }
    }
    if (n.camera >= 0) {
      if (static_cast<std::size_t>(n.camera) >= model.cameras.size())
        fail(file, np + "/camera", "camera " + std::to_string(n.camera) + " does not exist");
      node.camera = read_camera(model.cameras[static_cast<std::size_t>(n.camera)], static_cast<std::size_t>(n.camera), file);
    }
    if (json_node != nullptr) {
      const json* use_light = find_path(*json_node, {"extensions", "KHR_lights_punctual"});
      if (use_light != nullptr && !(use_light->is_object() && use_light->contains("light")))
        fail(file, np + "/extensions/KHR_lights_punctual", "must be an object with the light's index, such as {\"light\": 0}");
      if (const json* light = find_path(*json_node, {"extensions", "KHR_lights_punctual", "light"})) {
        if (!light->is_number_integer() || light->get<std::int64_t>() < 0 || light->get<std::uint64_t>() >= lights.size())
          fail(file, np + "/extensions/KHR_lights_punctual/light", "light " + light->dump() + " does not exist");
        node.light = lights[light->get<std::size_t>()];
      }
      node.extras_json = as_written(text, item(nodes_as_written, i), "extras");
    }
    out.nodes.push_back(std::move(node));
    for (Node& instance : more_instances) out.nodes.push_back(std::move(instance));
  }
  if (!model.scenes.empty()) {
    const std::size_t shown = model.defaultScene < 0 ? 0 : static_cast<std::size_t>(model.defaultScene);
    out.extras_pointer = pointer("scenes", shown) + "/extras";
    out.extras_json = as_written(text, item(items_as_written(text, "scenes"), shown), "extras");
  }
}

}  // namespace sks::gltf

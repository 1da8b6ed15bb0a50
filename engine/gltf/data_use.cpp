#include "engine/gltf/data_use.hpp"

#include <limits>

#include "engine/gltf/json_access.hpp"
#include "engine/gltf/mesh_instancing.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;
using namespace json_access;

bool is_read_attribute(const std::string& name) { return name == "POSITION" || name == "TEXCOORD_0"; }

void refer(std::vector<std::string>& places, int index, const std::string& place) {
  if (index >= 0 && static_cast<std::size_t>(index) < places.size() && places[static_cast<std::size_t>(index)].empty())
    places[static_cast<std::size_t>(index)] = place;
}

int accessor_at(const json& object, const char* key) {
  const std::optional<std::size_t> i = index(object, key);
  return i && *i < static_cast<std::size_t>(std::numeric_limits<int>::max()) ? static_cast<int>(*i) : -1;
}

// Animations and skins are not read into the model; their accessors are named for warnings.
void refer_unread(const json& root, std::vector<std::string>& users) {
  if (const json* animations = member(root, "animations"); animations != nullptr && animations->is_array())
    for (std::size_t a = 0; a < animations->size(); ++a)
      if (const json* samplers = member((*animations)[a], "samplers"); samplers != nullptr && samplers->is_array())
        for (std::size_t s = 0; s < samplers->size(); ++s) {
          const std::string sp = "/animations/" + std::to_string(a) + "/samplers/" + std::to_string(s);
          refer(users, accessor_at((*samplers)[s], "input"), sp + "/input");
          refer(users, accessor_at((*samplers)[s], "output"), sp + "/output");
        }
  if (const json* skins = member(root, "skins"); skins != nullptr && skins->is_array())
    for (std::size_t s = 0; s < skins->size(); ++s)
      refer(users, accessor_at((*skins)[s], "inverseBindMatrices"), "/skins/" + std::to_string(s) + "/inverseBindMatrices");
}

void refer_views(const tinygltf::Model& model, int accessor, const std::string& reader, DataUse& use) {
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
  refer(use.view_reader, a.bufferView, reader);
  if (a.sparse.isSparse) {
    refer(use.view_reader, a.sparse.indices.bufferView, reader);
    refer(use.view_reader, a.sparse.values.bufferView, reader);
  }
}

}  // namespace

std::string named(const std::string& pointer, const std::string& name) {
  return name.empty() ? pointer : pointer + " \"" + name + "\"";
}

DataUse find_data_use(const tinygltf::Model& model, const json& root) {
  DataUse use;
  use.accessor_reader.resize(model.accessors.size());
  use.accessor_user.resize(model.accessors.size());
  use.view_reader.resize(model.bufferViews.size());
  use.view_for_image.resize(model.bufferViews.size());
  use.buffer_reader.resize(model.buffers.size());
  use.buffer_for_image.resize(model.buffers.size());
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const tinygltf::Mesh& mesh = model.meshes[m];
    const std::string mp = named("/meshes/" + std::to_string(m), mesh.name);
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string pp = mp + "/primitives/" + std::to_string(p);
      const bool triangles = prim.mode >= TINYGLTF_MODE_TRIANGLES;
      for (const auto& [name, accessor] : prim.attributes) {
        refer(use.accessor_user, accessor, pp + "/attributes/" + name);
        if (triangles && is_read_attribute(name)) refer(use.accessor_reader, accessor, pp + "/attributes/" + name);
      }
      refer(use.accessor_user, prim.indices, pp + "/indices");
      if (triangles) refer(use.accessor_reader, prim.indices, pp + "/indices");
      for (std::size_t t = 0; t < prim.targets.size(); ++t)
        for (const auto& [name, accessor] : prim.targets[t])
          refer(use.accessor_user, accessor, pp + "/targets/" + std::to_string(t) + "/" + name);
    }
  }
  if (const json* nodes = member(root, "nodes"); nodes != nullptr && nodes->is_array())
    for (std::size_t n = 0; n < nodes->size(); ++n)
      for (const auto& [accessor, reader] : instancing_accessors((*nodes)[n], "/nodes/" + std::to_string(n))) {
        refer(use.accessor_user, accessor, reader);
        refer(use.accessor_reader, accessor, reader);
      }
  refer_unread(root, use.accessor_user);
  for (std::size_t a = 0; a < model.accessors.size(); ++a)
    if (!use.accessor_reader[a].empty()) refer_views(model, static_cast<int>(a), use.accessor_reader[a], use);
  for (const tinygltf::Image& image : model.images)
    if (image.bufferView >= 0 && static_cast<std::size_t>(image.bufferView) < use.view_for_image.size())
      use.view_for_image[static_cast<std::size_t>(image.bufferView)] = true;
  for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
    const int buffer = model.bufferViews[v].buffer;
    if (buffer < 0 || static_cast<std::size_t>(buffer) >= model.buffers.size()) continue;
    refer(use.buffer_reader, buffer, use.view_reader[v]);
    if (use.view_for_image[v]) use.buffer_for_image[static_cast<std::size_t>(buffer)] = true;
  }
  return use;
}

}  // namespace sks::gltf

#include "engine/gltf/unread_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "engine/gltf/accessor_reader.hpp"
#include "engine/gltf/data_checks.hpp"
#include "engine/gltf/json_access.hpp"
#include "engine/gltf/json_warner.hpp"
#include "engine/gltf/rig_checks.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;
using namespace json_access;

// Every empty array outside extras: glTF's schema wants at least one item in each.
void warn_of_empty_arrays(const json& value, const std::string& at, const Warner& warn) {
  if (value.is_array()) {
    if (value.empty()) warn(at, "an empty array (glTF leaves out what would be empty)");
    for (std::size_t i = 0; i < value.size(); ++i) warn_of_empty_arrays(value[i], at + "/" + std::to_string(i), warn);
  } else if (value.is_object()) {
    for (const auto& [key, item] : value.items())
      if (key != "extras") warn_of_empty_arrays(item, at + "/" + escaped(key), warn);
  }
}

// Extensions: each an object, each declared in extensionsUsed, and what is required also used.
void gather_extensions(const json& value, const std::string& at, std::map<std::string, std::string>& used, const Warner& warn) {
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) gather_extensions(value[i], at + "/" + std::to_string(i), used, warn);
    return;
  }
  if (!value.is_object()) return;
  for (const auto& [key, item] : value.items()) {
    if (key == "extras") continue;
    const std::string here = at + "/" + escaped(key);
    if (key == "extensions" && item.is_object()) {
      for (const auto& [name, body] : item.items()) {
        const std::string ep = here + "/" + escaped(name);
        if (!body.is_object()) warn(ep, "an extension's value must be an object");
        used.emplace(name, ep);
      }
    }
    gather_extensions(item, here, used, warn);
  }
}

void check_extension_lists(const json& root, const Warner& warn) {
  std::map<std::string, std::string> used;
  gather_extensions(root, "", used, warn);
  std::set<std::string> declared;
  for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
    const json* names = member(root, list);
    if (names == nullptr || !names->is_array()) continue;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < names->size(); ++i) {
      const std::string name = (*names)[i].is_string() ? (*names)[i].get<std::string>() : "";
      if (!seen.insert(name).second) warn(std::string("/") + list + "/" + std::to_string(i), "'" + name + "' is listed twice");
      if (std::string(list) == "extensionsUsed") declared.insert(name);
      else if (!declared.contains(name)) warn(std::string("/") + list, "'" + name + "' is required but not in extensionsUsed");
    }
  }
  for (const auto& [name, where] : used)
    if (!declared.contains(name)) warn(where, "the extension " + name + " is not declared in extensionsUsed");
}

void check_asset(const json& root, const Warner& warn) {
  const json* asset = member(root, "asset");
  if (asset == nullptr) return;
  const std::string version = text(*asset, "version"), minimum = text(*asset, "minVersion");
  if (!minimum.empty() && minimum > version) warn("/asset/minVersion", "'" + minimum + "' is later than the version '" + version + "'");
}

// The layout of views in buffers that hold no data, against what the JSON declares (views in
// loaded buffers are checked against the data itself, file_checks.hpp); and what the JSON alone
// says wrong of any view.
void check_declared_layout(const json& root, const tinygltf::Model& model, const Warner& warn) {
  const json* buffers = member(root, "buffers");
  if (buffers != nullptr && buffers->is_array())
    for (std::size_t i = 0; i < buffers->size(); ++i)
      if (index((*buffers)[i], "byteLength") == std::size_t{0}) warn("/buffers/" + std::to_string(i) + "/byteLength", "must be at least 1");
  const json* views = member(root, "bufferViews");
  if (views == nullptr || !views->is_array()) return;
  for (std::size_t i = 0; i < views->size(); ++i) {
    const json& v = (*views)[i];
    const std::string vp = "/bufferViews/" + std::to_string(i);
    const std::size_t length = index(v, "byteLength").value_or(0), offset = index(v, "byteOffset").value_or(0);
    const std::optional<std::size_t> stride = index(v, "byteStride");
    if (stride && *stride > length && length > 0)
      warn(vp + "/byteStride", std::to_string(*stride) + " is more than the view's byteLength, " + std::to_string(length));
    if (!in_unloaded_buffer(model, static_cast<int>(i))) continue;
    if (length == 0) warn(vp + "/byteLength", "must be at least 1");
    if (stride && (*stride < 4 || *stride > 252 || *stride % 4 != 0))
      warn(vp + "/byteStride", std::to_string(*stride) + " is not a multiple of 4 from 4 to 252");
    const std::size_t buffer = static_cast<std::size_t>(model.bufferViews[i].buffer);
    const std::size_t available = index((*buffers)[buffer], "byteLength").value_or(0);
    if (offset > available) warn(vp + "/byteOffset", "lies beyond buffer " + std::to_string(buffer) + "'s byteLength");
    else if (length > available - offset) warn(vp + "/byteLength", "runs past buffer " + std::to_string(buffer) + "'s byteLength");
  }
}

std::size_t component_bytes(std::size_t type) { return type == 5120 || type == 5121 ? 1 : type == 5122 || type == 5123 ? 2 : 4; }

std::size_t type_components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

// Accessors in buffers that hold no data, against what the JSON declares (the others are
// checked against their data, file_checks.hpp).
void check_accessors(const json& root, const tinygltf::Model& model, const Warner& warn) {
  const json* accessors = member(root, "accessors");
  if (accessors == nullptr || !accessors->is_array()) return;
  const json* views = member(root, "bufferViews");
  for (std::size_t i = 0; i < accessors->size(); ++i) {
    const json& a = (*accessors)[i];
    const std::string ap = "/accessors/" + std::to_string(i);
    // A byteOffset of 0 is harmless, but glTF allows it only with a bufferView (others file_checks names).
    if (index(a, "byteOffset") == std::size_t{0} && member(a, "bufferView") == nullptr) warn(ap + "/byteOffset", "given without a bufferView");
    if (!lies_in_unloaded_buffer(model, model.accessors[i])) continue;
    if (const json* sparse = member(a, "sparse")) {
      for (const char* part : {"indices", "values"})
        if (const json* p = member(*sparse, part)) {
          const std::optional<std::size_t> sv = index(*p, "bufferView");
          if (sv && *sv < count(root, "bufferViews") && member((*views)[*sv], "byteStride") != nullptr)
            warn(ap + "/sparse/" + part + "/bufferView", "sparse data must be packed: its bufferView has a byteStride");
        }
      if (const auto n = index(*sparse, "count"); n && *n > index(a, "count").value_or(0))
        warn(ap + "/sparse/count", "more substitutions than the accessor has elements");
    }
    const std::optional<std::size_t> view = index(a, "bufferView");
    if (!view || !in_unloaded_buffer(model, static_cast<int>(*view))) continue;
    const json& v = (*views)[*view];
    const std::size_t size = component_bytes(index(a, "componentType").value_or(5126));
    const std::size_t components = type_components(text(a, "type"));
    const std::size_t offset = index(a, "byteOffset").value_or(0), view_offset = index(v, "byteOffset").value_or(0);
    if (offset % size != 0) warn(ap + "/byteOffset", "not a multiple of the component size, " + std::to_string(size));
    else if ((offset + view_offset) % size != 0) warn(ap, "its data does not start on a multiple of the component size in the buffer");
    const std::string type = text(a, "type");
    // Matrix columns of 1- and 2-byte components start on 4-byte boundaries (glTF 3.6.2.4).
    if ((type == "MAT2" && size == 1) || (type == "MAT3" && size <= 2))
      if (offset % 4 != 0) warn(ap + "/byteOffset", "matrix columns must start on 4-byte boundaries");
    const std::size_t element = size * components, n = index(a, "count").value_or(0);
    const std::size_t stride = index(v, "byteStride").value_or(element);
    if (components != 0 && stride < element) warn(ap, "its elements (" + std::to_string(element) + " bytes) are longer than the bufferView's byteStride");
    const std::size_t length = index(v, "byteLength").value_or(0);
    if (components != 0 && n > 0 && (offset > length || stride * (n - 1) + element > length - offset))
      warn(ap, "runs past its bufferView's byteLength");
  }
}

bool is_semantic(const std::string& name, bool target) {
  if (name.empty()) return false;
  if (name[0] == '_') return true;
  if (name == "POSITION" || name == "NORMAL" || name == "TANGENT") return true;
  for (const char* set : {"TEXCOORD_", "COLOR_", "JOINTS_", "WEIGHTS_"}) {
    const std::string prefix = set;
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    const bool number = !digits.empty() && std::all_of(digits.begin(), digits.end(), ::isdigit) && (digits == "0" || digits[0] != '0');
    return number && (!target || prefix == "TEXCOORD_" || prefix == "COLOR_");
  }
  return false;
}

// TEXCOORD_0, TEXCOORD_1, ... with no gap; the same for COLOR_, JOINTS_ and WEIGHTS_.
bool sets_continuous(const json& attributes) {
  for (const char* set : {"TEXCOORD_", "COLOR_", "JOINTS_", "WEIGHTS_"}) {
    std::size_t highest = 0, present = 0;
    for (const auto& [name, value] : attributes.items())
      if (name.rfind(set, 0) == 0 && is_semantic(name, false)) {
        highest = std::max(highest, std::stoul(name.substr(std::string(set).size())) + 1);
        ++present;
      }
    if (present != highest) return false;
  }
  return true;
}

std::size_t accessor_count(const json& root, const json* reference) {
  const std::optional<std::size_t> i = index(reference);
  if (!i || *i >= count(root, "accessors")) return 0;
  return index(root["accessors"][*i], "count").value_or(0);
}

void check_primitive(const json& root, const json& p, const std::string& pp, std::size_t& targets, const Warner& warn) {
  const json* attributes = member(p, "attributes");
  if (attributes == nullptr || !attributes->is_object()) return;
  for (const auto& [name, value] : attributes->items()) {
    const std::string at = pp + "/attributes/" + escaped(name);
    if (!is_semantic(name, false)) warn(at, "'" + name + "' is not a glTF attribute name (custom ones start with '_')");
    if (name[0] == '_' && index(&value) && *index(&value) < count(root, "accessors") &&
        index(root["accessors"][*index(&value)], "componentType") == std::size_t{5125})
      warn(at, "vertex attributes may not be UNSIGNED_INT");
  }
  for (const auto& [name, value] : attributes->items()) {
    const auto a = index(&value);
    if (!a || *a >= count(root, "accessors")) continue;
    const json& accessor = root["accessors"][*a];
    const auto view = index(accessor, "bufferView");
    if (!view || *view >= count(root, "bufferViews")) continue;
    const json& v = root["bufferViews"][*view];
    // Vertex attributes start, and stride, on 4-byte boundaries (glTF 3.6.2.4).
    if ((index(accessor, "byteOffset").value_or(0) + index(v, "byteOffset").value_or(0)) % 4 != 0 || index(v, "byteStride").value_or(0) % 4 != 0)
      warn(pp + "/attributes/" + escaped(name), "its data does not start on a 4-byte boundary");
  }
  if (!sets_continuous(*attributes)) warn(pp + "/attributes", "numbered sets (TEXCOORD_n, COLOR_n, ...) must run from 0 without gaps");
  std::size_t joints = 0, weights = 0;
  for (const auto& [name, value] : attributes->items()) {
    joints += name.rfind("JOINTS_", 0) == 0 ? 1 : 0;
    weights += name.rfind("WEIGHTS_", 0) == 0 ? 1 : 0;
  }
  if (joints != weights) warn(pp + "/attributes", "as many JOINTS_n as WEIGHTS_n are needed");
  const std::size_t vertices = accessor_count(root, member(*attributes, "POSITION"));
  const json* list = member(p, "targets");
  targets = list != nullptr && list->is_array() ? list->size() : 0;
  for (std::size_t t = 0; t < targets; ++t) {
    if (!(*list)[t].is_object()) continue;
    for (const auto& [name, value] : (*list)[t].items()) {
      const std::string at = pp + "/targets/" + std::to_string(t) + "/" + escaped(name);
      if (!is_semantic(name, true)) warn(at, "'" + name + "' is not an attribute a morph target may move");
      else if (!attributes->contains(name)) warn(at, "the primitive has no " + name + " for this target to move");
      if (!index(&value) || *index(&value) >= count(root, "accessors")) {
        warn(at, "refers to accessor " + value.dump() + ", which does not exist");
        continue;
      }
      const json& a = root["accessors"][*index(&value)];
      if (index(a, "count").value_or(0) != vertices) warn(at, "its element count differs from POSITION's");
      if (name == "POSITION" && (member(a, "min") == nullptr || member(a, "max") == nullptr)) warn(at, "a POSITION accessor needs min and max");
    }
  }
}

// The texture coordinate sets a material's textures ask for.
std::size_t sets_needed(const json& material) {
  std::size_t needed = 0;
  const auto look = [&](const json* info) {
    if (info != nullptr && info->is_object()) needed = std::max(needed, index(*info, "texCoord").value_or(0) + 1);
  };
  for (const char* slot : {"normalTexture", "occlusionTexture", "emissiveTexture"}) look(member(material, slot));
  if (const json* pbr = member(material, "pbrMetallicRoughness"))
    for (const char* slot : {"baseColorTexture", "metallicRoughnessTexture"}) look(member(*pbr, slot));
  return needed;
}

void check_meshes(const json& root, const Warner& warn) {
  const json* meshes = member(root, "meshes");
  if (meshes == nullptr || !meshes->is_array()) return;
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    const json& mesh = (*meshes)[m];
    const std::string mp = "/meshes/" + std::to_string(m);
    const json* primitives = member(mesh, "primitives");
    if (primitives == nullptr || !primitives->is_array()) continue;
    std::optional<std::size_t> targets_each;
    for (std::size_t p = 0; p < primitives->size(); ++p) {
      const std::string pp = mp + "/primitives/" + std::to_string(p);
      std::size_t targets = 0;
      check_primitive(root, (*primitives)[p], pp, targets, warn);
      if (targets_each && *targets_each != targets) warn(pp + "/targets", "every primitive of a mesh needs as many morph targets");
      targets_each = targets;
      const std::optional<std::size_t> material = index((*primitives)[p], "material");
      const json* attributes = member((*primitives)[p], "attributes");
      if (material && *material < count(root, "materials") && attributes != nullptr) {
        std::size_t sets = 0;
        while (attributes->contains("TEXCOORD_" + std::to_string(sets))) ++sets;
        if (sets < sets_needed(root["materials"][*material]))
          warn(pp + "/material", "its textures ask for more texture coordinate sets than the primitive has");
      }
    }
    if (const json* weights = member(mesh, "weights"); weights != nullptr && weights->is_array() && targets_each && weights->size() != *targets_each)
      warn(mp + "/weights", "one weight per morph target is needed");
  }
}

void check_textures(const json& root, const Warner& warn) {
  const json* textures = member(root, "textures");
  if (textures != nullptr && textures->is_array())
    for (std::size_t t = 0; t < textures->size(); ++t) {
      const std::string tp = "/textures/" + std::to_string(t);
      check_reference((*textures)[t], "sampler", root, "samplers", tp, warn);
      check_reference((*textures)[t], "source", root, "images", tp, warn);
    }
  const json* materials = member(root, "materials");
  if (materials != nullptr && materials->is_array())
    for (std::size_t m = 0; m < materials->size(); ++m) {
      const std::string mp = "/materials/" + std::to_string(m);
      if (const json* occlusion = member((*materials)[m], "occlusionTexture"))
        check_reference(*occlusion, "index", root, "textures", mp + "/occlusionTexture", warn);
      if (const json* pbr = member((*materials)[m], "pbrMetallicRoughness"))
        if (const json* mr = member(*pbr, "metallicRoughnessTexture"))
          check_reference(*mr, "index", root, "textures", mp + "/pbrMetallicRoughness/metallicRoughnessTexture", warn);
    }
  const json* images = member(root, "images");
  if (images != nullptr && images->is_array())
    for (std::size_t i = 0; i < images->size(); ++i) {
      const json& image = (*images)[i];
      const std::string ip = "/images/" + std::to_string(i);
      if (member(image, "bufferView") != nullptr && member(image, "mimeType") == nullptr)
        warn(ip + "/bufferView", "an image in a bufferView needs a mimeType");
      if ((member(image, "bufferView") != nullptr) == (member(image, "uri") != nullptr)) warn(ip, "an image needs either a uri or a bufferView");
    }
}

void check_cameras(const json& root, const Warner& warn) {
  const json* cameras = member(root, "cameras");
  if (cameras == nullptr || !cameras->is_array()) return;
  for (std::size_t c = 0; c < cameras->size(); ++c) {
    const json& camera = (*cameras)[c];
    const std::string type = text(camera, "type");
    if (member(camera, type == "perspective" ? "orthographic" : "perspective") != nullptr)
      warn("/cameras/" + std::to_string(c), "holds both a perspective and an orthographic projection; its type '" + type + "' is used");
  }
}

}  // namespace

void warn_of_unread_faults(const json& root, const tinygltf::Model& model, const std::string& file, std::vector<std::string>& warnings) {
  const Warner warn(file, warnings);
  warn_of_empty_arrays(root, "", warn);
  check_extension_lists(root, warn);
  check_asset(root, warn);
  check_declared_layout(root, model, warn);
  check_accessors(root, model, warn);
  check_meshes(root, warn);
  warn_of_rig_faults(root, warn);
  check_textures(root, warn);
  check_cameras(root, warn);
  warn_of_data_faults(root, model, file, warnings);
}

}  // namespace sks::gltf

#include "engine/gltf/mesh_instancing.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/gltf/accessor_reader.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/json_access.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;
using namespace json_access;

constexpr const char* extension = "EXT_mesh_gpu_instancing";

const json* attributes_of(const json& json_node) {
  const json* extensions = member(json_node, "extensions");
  const json* instancing = extensions != nullptr ? member(*extensions, extension) : nullptr;
  return instancing != nullptr ? member(*instancing, "attributes") : nullptr;
}

// The attribute's values as `components` numbers an instance, `count` instances.
std::vector<double> read_attribute(const tinygltf::Model& model, const json& attributes, const char* name, std::size_t components,
                                   std::size_t& count, const std::string& at, const std::string& file) {
  const json* reference = member(attributes, name);
  if (reference == nullptr) return {};
  const std::string ap = at + "/" + name;
  const std::optional<std::size_t> accessor = index(reference);
  if (!accessor || *accessor >= model.accessors.size()) fail(file, ap, "accessor " + reference->dump() + " does not exist");
  const tinygltf::Accessor& a = model.accessors[*accessor];
  const bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (!is_float && !(std::string(name) == "ROTATION" && a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
                                                                         a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)))
    fail(file, ap, "must be FLOAT" + std::string(std::string(name) == "ROTATION" ? ", or normalized BYTE or SHORT" : ""));
  const std::optional<AccessorValues> values = read_values(model, static_cast<int>(*accessor), file);
  if (!values || values->components != components)
    fail(file, ap, values ? "must be " + std::string(components == 3 ? "VEC3" : "VEC4") : "its accessor holds no data");
  if (count != 0 && values->count() != count)
    fail(file, ap, std::to_string(values->count()) + " instances, where the other attributes have " + std::to_string(count));
  count = values->count();
  for (std::size_t i = 0; i < values->values.size(); ++i)
    if (!std::isfinite(values->values[i])) fail(file, ap, "instance " + std::to_string(i / components) + " is not finite");
  return values->values;
}

}  // namespace

std::vector<std::pair<int, std::string>> instancing_accessors(const json& json_node, const std::string& node_pointer) {
  std::vector<std::pair<int, std::string>> out;
  const json* attributes = attributes_of(json_node);
  if (attributes == nullptr || !attributes->is_object()) return out;
  for (const auto& [name, reference] : attributes->items())
    if (const std::optional<std::size_t> i = index(&reference))
      out.emplace_back(static_cast<int>(*i), node_pointer + "/extensions/" + extension + "/attributes/" + name);
  return out;
}

std::optional<std::vector<glm::dmat4>> instance_transforms(const tinygltf::Model& model, const json& json_node, const std::string& node_pointer,
                                                           const std::string& file) {
  const json* extensions = member(json_node, "extensions");
  if (extensions == nullptr || member(*extensions, extension) == nullptr) return std::nullopt;
  const std::string at = node_pointer + "/extensions/" + extension + "/attributes";
  const json* attributes = attributes_of(json_node);
  if (attributes == nullptr || !attributes->is_object()) fail(file, at, "missing, or not an object");
  std::size_t count = 0;
  const std::vector<double> t = read_attribute(model, *attributes, "TRANSLATION", 3, count, at, file);
  const std::vector<double> r = read_attribute(model, *attributes, "ROTATION", 4, count, at, file);
  const std::vector<double> s = read_attribute(model, *attributes, "SCALE", 3, count, at, file);
  if (count == 0) fail(file, at, "needs TRANSLATION, ROTATION or SCALE");
  std::vector<glm::dmat4> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    glm::dmat4 m(1.0);
    if (!t.empty()) m = glm::translate(m, glm::dvec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
    if (!r.empty()) {
      const glm::dquat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);  // stored x, y, z, w
      if (std::abs(glm::length(q) - 1.0) > 1e-3) fail(file, at + "/ROTATION", "instance " + std::to_string(i) + " is not a unit quaternion");
      m = m * glm::mat4_cast(glm::normalize(q));
    }
    if (!s.empty()) m = glm::scale(m, glm::dvec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
    out.push_back(m);
  }
  return out;
}

}  // namespace sks::gltf

#include "engine/gltf/json_shape.hpp"

#include <cmath>
#include <limits>
#include <span>

#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/json_access.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;

enum class Type {
  index,      // a whole number, 0 or more, that fits an int (tinygltf keeps indices as int)
  size,       // a whole number, 0 or more (offsets, lengths, counts)
  integer,    // a whole number (enums: componentType, mode, target)
  stride,     // a bufferView's byteStride: a multiple of 4 from 4 to 252, as the format says
  number,
  string,
  boolean,
  object,     // checked against the member's shape, when it has one
  numbers,    // an array of numbers
  indices,    // an array of indices
  objects,    // an array of objects, each checked against the member's shape
  index_map,  // an object whose every value is an index (a primitive's attributes)
};

struct Member {
  const char* name;
  Type type;
  bool required = false;
  std::span<const Member> shape = {};
};

constexpr Member sparse_indices[] = {{"bufferView", Type::index, true}, {"byteOffset", Type::size}, {"componentType", Type::integer, true}};
constexpr Member sparse_values[] = {{"bufferView", Type::index, true}, {"byteOffset", Type::size}};
constexpr Member sparse[] = {{"count", Type::size, true}, {"indices", Type::object, true, sparse_indices},
                             {"values", Type::object, true, sparse_values}};
constexpr Member accessor[] = {{"bufferView", Type::index}, {"byteOffset", Type::size},     {"componentType", Type::integer, true},
                               {"normalized", Type::boolean}, {"count", Type::size, true},  {"type", Type::string, true},
                               {"max", Type::numbers},        {"min", Type::numbers},       {"sparse", Type::object, false, sparse}};
constexpr Member buffer_view[] = {{"buffer", Type::index, true}, {"byteOffset", Type::size}, {"byteLength", Type::size, true},
                                  {"byteStride", Type::stride}, {"target", Type::integer}};
constexpr Member buffer[] = {{"uri", Type::string}, {"byteLength", Type::size, true}};
constexpr Member primitive[] = {{"attributes", Type::index_map, true}, {"indices", Type::index}, {"material", Type::index},
                                {"mode", Type::integer}, {"targets", Type::objects}};
constexpr Member mesh[] = {{"primitives", Type::objects, true, primitive}, {"weights", Type::numbers}};
constexpr Member node[] = {{"name", Type::string},     {"camera", Type::index},       {"mesh", Type::index},
                           {"skin", Type::index},      {"children", Type::indices},   {"matrix", Type::numbers},
                           {"rotation", Type::numbers}, {"scale", Type::numbers},     {"translation", Type::numbers},
                           {"weights", Type::numbers}, {"extensions", Type::object}};
constexpr Member scene[] = {{"nodes", Type::indices}};
constexpr Member perspective[] = {{"yfov", Type::number, true}, {"znear", Type::number, true}, {"zfar", Type::number},
                                  {"aspectRatio", Type::number}};
constexpr Member orthographic[] = {{"xmag", Type::number, true}, {"ymag", Type::number, true}, {"zfar", Type::number, true},
                                   {"znear", Type::number, true}};
constexpr Member camera[] = {{"type", Type::string, true}, {"perspective", Type::object, false, perspective},
                             {"orthographic", Type::object, false, orthographic}};
constexpr Member texture_info[] = {{"index", Type::index, true}, {"texCoord", Type::index}, {"scale", Type::number},
                                   {"strength", Type::number}, {"extensions", Type::object}};
constexpr Member pbr[] = {{"baseColorFactor", Type::numbers}, {"baseColorTexture", Type::object, false, texture_info},
                          {"metallicFactor", Type::number}, {"roughnessFactor", Type::number},
                          {"metallicRoughnessTexture", Type::object, false, texture_info}};
constexpr Member material[] = {{"name", Type::string},
                               {"pbrMetallicRoughness", Type::object, false, pbr},
                               {"normalTexture", Type::object, false, texture_info},
                               {"occlusionTexture", Type::object, false, texture_info},
                               {"emissiveTexture", Type::object, false, texture_info},
                               {"emissiveFactor", Type::numbers},
                               {"alphaMode", Type::string},
                               {"alphaCutoff", Type::number},
                               {"doubleSided", Type::boolean},
                               {"extensions", Type::object}};
constexpr Member texture[] = {{"sampler", Type::index}, {"source", Type::index}, {"extensions", Type::object}};
constexpr Member sampler[] = {{"magFilter", Type::integer}, {"minFilter", Type::integer}, {"wrapS", Type::integer},
                              {"wrapT", Type::integer}};
constexpr Member image[] = {{"uri", Type::string}, {"mimeType", Type::string}, {"bufferView", Type::index}};
constexpr Member top_level[] = {{"scene", Type::index},
                                {"materials", Type::objects, false, material},
                                {"textures", Type::objects, false, texture},
                                {"samplers", Type::objects, false, sampler},
                                {"images", Type::objects, false, image},
                                {"accessors", Type::objects, false, accessor},
                                {"bufferViews", Type::objects, false, buffer_view},
                                {"buffers", Type::objects, false, buffer},
                                {"meshes", Type::objects, false, mesh},
                                {"nodes", Type::objects, false, node},
                                {"scenes", Type::objects, false, scene},
                                {"cameras", Type::objects, false, camera}};

// A whole number from lowest to highest; 2.0 counts, as glTF allows integers written as floats.
bool whole(const json& v, double lowest, double highest) {
  if (!v.is_number()) return false;
  const double d = v.get<double>();
  return d == std::floor(d) && d >= lowest && d <= highest;
}

constexpr double int_max = std::numeric_limits<int>::max();

bool is_index(const json& v) { return whole(v, 0, int_max); }

void check_members(const json& object, std::span<const Member> members, const std::string& pointer, const std::string& file);

void check_value(const json& v, const Member& m, const std::string& pointer, const std::string& file) {
  switch (m.type) {
    case Type::index:
      if (!is_index(v)) fail(file, pointer, "expected an index (a whole number, 0 or more)");
      return;
    case Type::size:
      if (!whole(v, 0, 9007199254740992.0)) fail(file, pointer, "expected a whole number, 0 or more");
      return;
    case Type::integer:
      if (!whole(v, -int_max, int_max)) fail(file, pointer, "expected a whole number");
      return;
    case Type::stride:
      if (!whole(v, 4, 252) || std::fmod(v.get<double>(), 4.0) != 0.0)
        fail(file, pointer, v.dump() + " is not a multiple of 4 from 4 to 252");
      return;
    case Type::number:
      if (!v.is_number()) fail(file, pointer, "expected a number");
      return;
    case Type::string:
      if (!v.is_string()) fail(file, pointer, "expected a string");
      return;
    case Type::boolean:
      if (!v.is_boolean()) fail(file, pointer, "expected true or false");
      return;
    case Type::object:
      if (!v.is_object()) fail(file, pointer, "expected an object");
      check_members(v, m.shape, pointer, file);
      return;
    case Type::numbers:
      if (!v.is_array()) fail(file, pointer, "expected an array of numbers");
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!v[i].is_number()) fail(file, pointer + "/" + std::to_string(i), "expected a number");
      return;
    case Type::indices:
      if (!v.is_array()) fail(file, pointer, "expected an array of indices");
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!is_index(v[i])) fail(file, pointer + "/" + std::to_string(i), "expected an index (a whole number, 0 or more)");
      return;
    case Type::objects:
      if (!v.is_array()) fail(file, pointer, "expected an array of objects");
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string at = pointer + "/" + std::to_string(i);
        if (!v[i].is_object()) fail(file, at, "expected an object");
        check_members(v[i], m.shape, at, file);
      }
      return;
    case Type::index_map:
      if (!v.is_object()) fail(file, pointer, "expected an object of accessor indices");
      for (const auto& [key, value] : v.items())
        if (!is_index(value)) fail(file, pointer + "/" + json_access::escaped(key), "expected an accessor index (a whole number, 0 or more)");
      return;
  }
}

void check_members(const json& object, std::span<const Member> members, const std::string& pointer, const std::string& file) {
  for (const Member& m : members) {
    const auto it = object.find(m.name);
    const std::string at = pointer + "/" + m.name;
    if (it == object.end()) {
      if (m.required) fail(file, at, "missing");
      continue;
    }
    check_value(*it, m, at, file);
  }
}

}  // namespace

void check_json_shape(const json& root, const std::string& file) { check_members(root, top_level, "", file); }

}  // namespace sks::gltf

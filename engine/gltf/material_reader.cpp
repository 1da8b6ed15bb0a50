#include "engine/gltf/material_reader.hpp"

#include <cmath>

#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;

std::string pointer(const char* array, std::size_t i) { return std::string("/") + array + "/" + std::to_string(i); }

const json* member(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

std::uint16_t wrap_mode(int mode, const std::string& where, const std::string& file) {
  if (mode != 33071 && mode != 33648 && mode != 10497)  // CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT
    fail(file, where, std::to_string(mode) + " is not a wrap mode (33071, 33648 or 10497)");
  return static_cast<std::uint16_t>(mode);
}

// Two finite numbers.
glm::vec2 read_pair(const json& value, const std::string& where, const std::string& file) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number() ||
      !std::isfinite(value[0].get<double>()) || !std::isfinite(value[1].get<double>()))
    fail(file, where, "must be 2 finite numbers");
  return {static_cast<float>(value[0].get<double>()), static_cast<float>(value[1].get<double>())};
}

void read_texture_transform(const json& transform, TextureUse& use, const std::string& where, const std::string& file,
                            std::vector<std::string>& warnings) {
  if (!transform.is_object()) fail(file, where, "must be an object");
  if (const json* offset = member(transform, "offset")) use.offset = read_pair(*offset, where + "/offset", file);
  if (const json* scale = member(transform, "scale")) use.scale = read_pair(*scale, where + "/scale", file);
  if (const json* rotation = member(transform, "rotation")) {
    if (!rotation->is_number() || !std::isfinite(rotation->get<double>())) fail(file, where + "/rotation", "must be a finite number");
    use.rotation = static_cast<float>(rotation->get<double>());
  }
  if (const json* set = member(transform, "texCoord"); set != nullptr && !(set->is_number_integer() && set->get<std::int64_t>() == 0))
    warnings.push_back(file + ": " + where + "/texCoord: only TEXCOORD_0 is drawn; this texture is drawn with it");
}

// `info`: a textureInfo's JSON (index, texCoord, extensions); `where` is its pointer.
TextureUse read_texture_use(const tinygltf::Model& model, const json& info, const std::string& where, const std::string& file,
                            std::vector<std::string>& warnings) {
  TextureUse use;
  const json* index = member(info, "index");
  if (index == nullptr || !index->is_number_integer() || index->get<std::int64_t>() < 0)
    fail(file, where + "/index", "missing, or not a texture index");
  const auto t = index->get<std::size_t>();
  if (t >= model.textures.size()) fail(file, where + "/index", "texture " + std::to_string(t) + " does not exist");
  if (const json* set = member(info, "texCoord"); set != nullptr && !(set->is_number_integer() && set->get<std::int64_t>() == 0))
    warnings.push_back(file + ": " + where + "/texCoord: only TEXCOORD_0 is drawn; this texture is drawn with it");
  if (const json* extensions = member(info, "extensions"))
    if (const json* transform = member(*extensions, "KHR_texture_transform"))
      read_texture_transform(*transform, use, where + "/extensions/KHR_texture_transform", file, warnings);
  const tinygltf::Texture& texture = model.textures[t];
  const std::string tp = pointer("textures", t);
  if (texture.source < 0) {
    warnings.push_back(file + ": " + tp + ": no image this program reads (a KTX2 or WebP extension's only?); drawn without it");
    return use;
  }
  if (static_cast<std::size_t>(texture.source) >= model.images.size())
    fail(file, tp + "/source", "image " + std::to_string(texture.source) + " does not exist");
  use.image = texture.source;
  if (texture.sampler >= 0) {
    if (static_cast<std::size_t>(texture.sampler) >= model.samplers.size())
      fail(file, tp + "/sampler", "sampler " + std::to_string(texture.sampler) + " does not exist");
    const tinygltf::Sampler& sampler = model.samplers[static_cast<std::size_t>(texture.sampler)];
    const std::string sp = pointer("samplers", static_cast<std::size_t>(texture.sampler));
    use.wrap_s = wrap_mode(sampler.wrapS, sp + "/wrapS", file);
    use.wrap_t = wrap_mode(sampler.wrapT, sp + "/wrapT", file);
  }
  return use;
}

template <std::size_t N>
void read_unit_numbers(const json& values, float (&out)[N], const std::string& where, const std::string& file) {
  if (!values.is_array() || values.size() != N) fail(file, where, "must have " + std::to_string(N) + " numbers");
  for (std::size_t i = 0; i < N; ++i) {
    const json& v = values[i];
    if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0)) fail(file, where, "numbers must be 0 to 1");
    out[i] = static_cast<float>(v.get<double>());
  }
}

Material read_material(const tinygltf::Model& model, const json& m, const std::string& mp, const std::string& file,
                       std::vector<std::string>& warnings) {
  Material out;
  if (const json* name = member(m, "name"); name != nullptr && name->is_string()) out.name = name->get<std::string>();
  if (const json* pbr = member(m, "pbrMetallicRoughness")) {
    if (const json* factor = member(*pbr, "baseColorFactor")) {
      float c[4];
      read_unit_numbers(*factor, c, mp + "/pbrMetallicRoughness/baseColorFactor", file);
      out.base_color = glm::vec4(c[0], c[1], c[2], c[3]);
    }
    if (const json* info = member(*pbr, "baseColorTexture"))
      out.base_color_texture = read_texture_use(model, *info, mp + "/pbrMetallicRoughness/baseColorTexture", file, warnings);
  }
  if (const json* factor = member(m, "emissiveFactor")) {
    float c[3];
    read_unit_numbers(*factor, c, mp + "/emissiveFactor", file);
    out.emissive = glm::vec3(c[0], c[1], c[2]);
  }
  // Without a factor an emissive texture stays dark: glTF's default emissiveFactor is black.
  if (const json* info = member(m, "emissiveTexture"))
    out.emissive_texture = read_texture_use(model, *info, mp + "/emissiveTexture", file, warnings);
  if (const json* info = member(m, "normalTexture")) {
    out.normal_texture = read_texture_use(model, *info, mp + "/normalTexture", file, warnings);
    if (const json* scale = member(*info, "scale")) {
      if (!scale->is_number() || !std::isfinite(scale->get<double>())) fail(file, mp + "/normalTexture/scale", "must be a finite number");
      out.normal_scale = static_cast<float>(scale->get<double>());
    }
  }
  if (const json* extensions = member(m, "extensions"))
    if (const json* strength = member(*extensions, "KHR_materials_emissive_strength"))
      if (const json* value = member(*strength, "emissiveStrength")) {
        const std::string sp = mp + "/extensions/KHR_materials_emissive_strength/emissiveStrength";
        if (!value->is_number() || !(value->get<double>() >= 0.0 && std::isfinite(value->get<double>())))
          fail(file, sp, "must be a number of at least 0");
        out.emissive *= static_cast<float>(value->get<double>());
      }
  if (const json* mode = member(m, "alphaMode")) {
    const std::string text = mode->is_string() ? mode->get<std::string>() : "";
    if (text == "OPAQUE") out.alpha_mode = AlphaMode::opaque;
    else if (text == "MASK") out.alpha_mode = AlphaMode::mask;
    else if (text == "BLEND") out.alpha_mode = AlphaMode::blend;
    else fail(file, mp + "/alphaMode", "must be OPAQUE, MASK or BLEND");
  }
  if (const json* cutoff = member(m, "alphaCutoff")) {
    if (!cutoff->is_number() || !(cutoff->get<double>() >= 0.0 && std::isfinite(cutoff->get<double>())))
      fail(file, mp + "/alphaCutoff", "must be a number of at least 0");
    out.alpha_cutoff = static_cast<float>(cutoff->get<double>());
  }
  if (const json* sided = member(m, "doubleSided")) {
    if (!sided->is_boolean()) fail(file, mp + "/doubleSided", "must be true or false");
    out.double_sided = sided->get<bool>();
  }
  return out;
}

}  // namespace

std::vector<Material> read_materials(const tinygltf::Model& model, const json& root, const std::string& file,
                                     std::vector<std::string>& warnings) {
  std::vector<Material> materials;
  const json* list = member(root, "materials");
  if (list == nullptr) return materials;
  if (!list->is_array()) fail(file, "/materials", "must be an array");
  for (std::size_t i = 0; i < list->size(); ++i) {
    if (!(*list)[i].is_object()) fail(file, pointer("materials", i), "must be an object");
    materials.push_back(read_material(model, (*list)[i], pointer("materials", i), file, warnings));
  }
  return materials;
}

}  // namespace sks::gltf

#include "engine/gltf/gltf_loader.hpp"

#include <algorithm>
#include <limits>
#include <new>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/gltf/buffer_loader.hpp"
#include "engine/gltf/confined_files.hpp"
#include "engine/gltf/data_use.hpp"
#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/image_reader.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/core/json_position.hpp"
#include "engine/gltf/json_shape.hpp"
#include "engine/gltf/model_reader.hpp"
#include "engine/gltf/scene_files.hpp"
#include "engine/gltf/scene_reader.hpp"
#include "engine/gltf/unread_checks.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t max_file_bytes = std::size_t{1} << 30;
// tinygltf turns extras into its own values recursively; deep nesting would exhaust the stack.
constexpr int max_json_depth = 64;
// The JSON is read into two trees (the checks', then tinygltf's), each 30 to 120 bytes a value
// whatever the text takes: 12 million numbers in 24 MB once took 0.5 GB and 14 s. Four million
// values hold a scene of about 250,000 nodes.
constexpr std::size_t max_json_values = std::size_t{1} << 22;

void check_depth(std::string_view text, const std::string& file) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_json_depth) fail(file, "byte " + std::to_string(i), "JSON nested deeper than " + std::to_string(max_json_depth));
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// Neither JSON's first character nor a GLB's magic: a file of another kind given a glTF name.
bool starts_like_json(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && text[first] == '{';
}

json parse_json(std::string_view text, const std::string& file, bool binary) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") fail(file, "byte 0", "glTF JSON may not start with a byte-order mark");
  if (!binary && !starts_like_json(text))
    fail(file, "byte 0", "neither a GLB (it does not start with 'glTF') nor glTF JSON (it does not start with '{')");
  check_depth(text, file);
  if (const std::size_t values = json_value_count(text); values > max_json_values)
    fail(file, "", "its JSON holds about " + std::to_string(values) + " values; a glTF file's is at most " +
                       std::to_string(max_json_values) + " (binary data belongs in buffers)");
  try {
    json root = json::parse(text.begin(), text.end());
    if (!root.is_object()) fail(file, "", "the glTF JSON is not an object");
    const json* version = root.contains("asset") && root["asset"].is_object() && root["asset"].contains("version")
                              ? &root["asset"]["version"]
                              : nullptr;
    if (version == nullptr || !version->is_string() || version->get_ref<const std::string&>().rfind("2.", 0) != 0)
      fail(file, "/asset/version", "missing, or not a glTF 2 version");
    return root;
  } catch (const json::parse_error& e) {
    const std::string place = e.byte > 0 ? pointer_at(text, e.byte - 1) : "";
    fail(file, "byte " + std::to_string(e.byte) + (place.empty() ? "" : " (in " + place + ")"), "not valid JSON");
  } catch (const json::out_of_range& e) {
    // "number overflow parsing '1e309'": find the number to name its place.
    const std::string fault = number_overflow_fault(text, e.what());
    if (fault.empty()) fail(file, "", std::string("unreadable JSON: ") + e.what());
    throw GltfError(file + ": " + fault);
  } catch (const json::exception& e) {
    fail(file, "", std::string("unreadable JSON: ") + e.what());
  }
}

// What the presentation reads of the extensions a file may require; any other required one
// refuses the file by name (Draco-compressed meshes, say, would otherwise read as garbage).
constexpr std::string_view supported_required[] = {"EXT_mesh_gpu_instancing", "KHR_lights_punctual", "KHR_materials_emissive_strength",
                                                   "KHR_texture_transform"};

void check_required_extensions(const json& root, const std::string& file) {
  const auto required = root.find("extensionsRequired");
  if (required == root.end()) return;
  if (!required->is_array()) fail(file, "/extensionsRequired", "expected an array of extension names");
  for (std::size_t i = 0; i < required->size(); ++i) {
    const json& name = (*required)[i];
    const std::string at = "/extensionsRequired/" + std::to_string(i);
    if (!name.is_string()) fail(file, at, "expected an extension name");
    const std::string& text = name.get_ref<const std::string&>();
    if (std::find(std::begin(supported_required), std::end(supported_required), text) != std::end(supported_required)) continue;
    std::string reads;
    for (std::size_t k = 0; k < std::size(supported_required); ++k)
      reads += (k == 0 ? "" : k + 1 == std::size(supported_required) ? " and " : ", ") + std::string(supported_required[k]);
    fail(file, at, "the file requires the extension " + text + ", which sketchstage does not read (it reads " + reads + ")");
  }
}

Scene load(std::span<const std::uint8_t> bytes, const std::string& file, const ConfinedFolder& folder) {
  if (bytes.size() > max_file_bytes) fail(file, "", "larger than 1 GiB");
  const bool binary = looks_like_glb(bytes);
  GlbParts parts;
  if (binary) parts = split_glb(bytes, file);
  const std::string_view text = binary ? parts.json : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const json root = parse_json(text, file, binary);
  check_json_shape(root, file);
  check_required_extensions(root, file);
  try {
    Scene scene;
    if (parts.ignored_after > 0)
      scene.warnings.push_back(file + ": byte " + std::to_string(bytes.size() - parts.ignored_after) + ": " +
                               std::to_string(parts.ignored_after) + " bytes past the GLB's stated length are ignored");
    tinygltf::Model model = read_model(root, file);
    const DataUse use = find_data_use(model, root);
    load_buffers(model, root, use, BufferSources{binary, parts.bin, &folder}, file, scene.warnings);
    read_scene(model, root, text, use, file, scene);
    warn_of_unread_faults(root, model, file, scene.warnings);
    scene.images = read_images(model, folder, file, scene.warnings);
    return scene;
  } catch (const json::exception& e) {
    fail(file, "", std::string("unexpected JSON: ") + e.what());  // a type the checks did not foresee
  }
}

}  // namespace

Scene load_gltf(const fs::path& path) {
  const std::string file = path.string();
  const std::vector<std::uint8_t> bytes = read_scene_file(path);
  std::error_code error;
  ConfinedFolder folder;
  folder.folder = fs::canonical(fs::absolute(path, error).parent_path(), error);
  if (error) throw GltfError(file + ": cannot resolve its folder: " + error.message());
  return load(bytes, file, folder);
}

Scene load_gltf_bytes(std::span<const std::uint8_t> bytes, const std::string& name) {
  const ConfinedFolder no_files;
  return load(bytes, name, no_files);
}

}  // namespace sks::gltf

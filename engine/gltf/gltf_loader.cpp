#include "engine/gltf/gltf_loader.hpp"

#include <limits>
#include <new>
#include <string_view>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/confined_files.hpp"
#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/image_reader.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/json_shape.hpp"
#include "engine/gltf/scene_reader.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t max_file_bytes = std::size_t{1} << 30;
// tinygltf turns extras into its own values recursively; deep nesting would exhaust the stack.
constexpr int max_json_depth = 64;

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

json parse_json(std::string_view text, const std::string& file) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") fail(file, "byte 0", "glTF JSON may not start with a byte-order mark");
  check_depth(text, file);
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
    fail(file, "byte " + std::to_string(e.byte), "not valid JSON");
  } catch (const json::exception& e) {
    fail(file, "", std::string("unreadable JSON: ") + e.what());  // a number beyond double range, say
  }
}

// Every buffer URI is checked before tinygltf resolves it, so that the faults tinygltf would
// report without a place get their JSON pointer.
void check_buffers(const json& root, bool binary, const ConfinedFolder& folder, const std::string& file) {
  // A malformed image URI is a malformed file (and the one that makes tinygltf 2.7 throw); a
  // missing image only a warning (image_reader.hpp).
  if (const auto images = root.find("images"); images != root.end() && images->is_array())
    for (std::size_t i = 0; i < images->size(); ++i)
      if ((*images)[i].is_object() && (*images)[i].contains("uri") && (*images)[i]["uri"].is_string())
        check_uri_syntax((*images)[i]["uri"].get_ref<const std::string&>(), file, "/images/" + std::to_string(i) + "/uri");
  const auto buffers = root.find("buffers");
  if (buffers == root.end() || !buffers->is_array()) return;
  for (std::size_t i = 0; i < buffers->size(); ++i) {
    const json& b = (*buffers)[i];
    const std::string bp = "/buffers/" + std::to_string(i);
    if (!b.is_object()) fail(file, bp, "not an object");
    const auto uri = b.find("uri");
    if (uri == b.end()) {
      if (!binary || i > 0) fail(file, bp, "no uri (only the first buffer of a .glb may go without)");
      continue;
    }
    if (!uri->is_string()) fail(file, bp + "/uri", "not a string");
    const std::string& text = uri->get_ref<const std::string&>();
    check_uri(text, file, bp + "/uri");
    if (text.rfind("data:", 0) == 0) continue;
    if (folder.folder.empty()) fail(file, bp + "/uri", "'" + text + "': external files are not read here");
    std::error_code error;
    if (!fs::is_regular_file(folder.folder / percent_decoded(text), error))
      fail(file, bp + "/uri", "'" + text + "' is not found beside the file");
  }
}

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? "tinygltf refused the file" : line;
}

Scene load(std::span<const std::uint8_t> bytes, const std::string& file, const ConfinedFolder& folder) {
  if (bytes.size() > max_file_bytes) fail(file, "", "larger than 1 GiB");
  const bool binary = looks_like_glb(bytes);
  const std::string_view text = binary ? split_glb(bytes, file).json
                                       : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const json root = parse_json(text, file);
  check_json_shape(root, file);
  check_buffers(root, binary, folder, file);

  tinygltf::Model model;
  std::string err;
  std::string warn;
  bool ok = false;
  try {
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(confined_callbacks(folder));
    loader.SetImageLoader(&store_encoded_image, nullptr);
    const std::string base = folder.folder.string();
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), base)
                : loader.LoadASCIIFromString(&model, &err, &warn, text.data(), static_cast<unsigned>(text.size()), base);
  } catch (const std::bad_alloc&) {
    fail(file, "tinygltf", "ran out of memory on a malformed value (a bad URI, say)");
  } catch (const std::exception& e) {
    fail(file, "tinygltf", e.what());
  }
  if (!ok) fail(file, "tinygltf", first_line(err));
  try {
    Scene scene = read_scene(model, root, file);
    scene.images = read_images(model, folder, file, scene.warnings);
    return scene;
  } catch (const json::exception& e) {
    fail(file, "", std::string("unexpected JSON: ") + e.what());  // a type the checks did not foresee
  }
}

}  // namespace

Scene load_gltf(const fs::path& path) {
  const std::string file = path.string();
  std::vector<std::uint8_t> bytes;
  try {
    bytes = read_whole_file(path);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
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

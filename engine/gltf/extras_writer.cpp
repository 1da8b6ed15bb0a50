#include "engine/gltf/extras_writer.hpp"

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;
using ordered = nlohmann::ordered_json;

bool refers_to_files(const ordered& root) {
  for (const char* list : {"buffers", "images"}) {
    const auto it = root.find(list);
    if (it == root.end() || !it->is_array()) continue;
    for (const ordered& item : *it) {
      if (!item.is_object()) continue;
      const auto uri = item.find("uri");
      if (uri != item.end() && uri->is_string() && uri->get_ref<const std::string&>().rfind("data:", 0) != 0) return true;
    }
  }
  return false;
}

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::weakly_canonical(fs::absolute(a).parent_path(), error) == fs::weakly_canonical(fs::absolute(b).parent_path(), error);
}

}  // namespace

void write_extras(const fs::path& source, const fs::path& target, const std::vector<ExtrasEdit>& edits) {
  const std::string file = source.string();
  std::vector<std::uint8_t> bytes;
  try {
    bytes = read_whole_file(source);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
  const bool binary = looks_like_glb(bytes);
  GlbParts parts;
  if (binary) parts = split_glb(bytes, file);
  const std::string_view text = binary ? parts.json : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());

  ordered root;
  try {
    root = ordered::parse(text.begin(), text.end());
  } catch (const ordered::parse_error& e) {
    fail(file, "byte " + std::to_string(e.byte), "not valid JSON");
  } catch (const ordered::exception& e) {
    fail(file, "", std::string("unreadable JSON: ") + e.what());
  }
  if (!root.is_object() || !root.contains("nodes") || !root["nodes"].is_array()) fail(file, "/nodes", "missing or not an array");
  if (refers_to_files(root) && !same_folder(source, target))
    fail(file, "/buffers", "refers to files beside it; save into the same folder (" + source.parent_path().string() + ")");

  ordered& nodes = root["nodes"];
  for (const ExtrasEdit& edit : edits) {
    const std::string np = "/nodes/" + std::to_string(edit.node);
    if (edit.node >= nodes.size()) fail(file, np, "no such node");
    ordered& node = nodes[edit.node];
    if (!node.is_object()) fail(file, np, "not an object");
    ordered& extras = node["extras"];
    if (extras.is_null()) extras = ordered::object();
    if (!extras.is_object()) fail(file, np + "/extras", "is not an object, so it cannot hold '" + edit.key + "'");
    extras[edit.key] = ordered::parse(edit.json_value);
  }

  std::vector<std::uint8_t> out;
  if (binary) {
    out = join_glb(root.dump(), parts.after_json);
  } else {
    // Keep the file's look: indented if it was written on several lines.
    const bool pretty = text.find('\n') != std::string_view::npos;
    const std::string json_text = root.dump(pretty ? 2 : -1) + (pretty ? "\n" : "");
    out.assign(json_text.begin(), json_text.end());
  }
  try {
    write_file_atomically(target, out);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
}

}  // namespace sks::gltf

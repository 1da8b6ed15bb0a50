#include "engine/gltf/extras_writer.hpp"

#include <algorithm>
#include <cctype>
#include <span>

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/gltf/confined_files.hpp"
#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/scene_files.hpp"
#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;
using ordered = nlohmann::ordered_json;

// The container the target's name asks for: .glb is binary, .gltf text, anything else as the source.
bool writes_glb(const fs::path& target, bool source_is_glb) {
  const std::string ext = lowercase_extension(target);
  if (ext == ".glb") return true;
  if (ext == ".gltf") return false;
  return source_is_glb;
}

// Buffer 0's external file, to become a GLB's BIN chunk; its URI is taken off the buffer.
std::vector<std::uint8_t> take_first_buffer_file(ordered& root, const fs::path& source) {
  const auto buffers = root.find("buffers");
  if (buffers == root.end() || !buffers->is_array() || buffers->empty() || !(*buffers)[0].is_object()) return {};
  ordered& first = (*buffers)[0];
  const auto uri = first.find("uri");
  if (uri == first.end() || !uri->is_string() || uri->get_ref<const std::string&>().rfind("data:", 0) == 0) return {};
  const std::string file = source.string();
  check_uri(uri->get<std::string>(), file, "/buffers/0/uri");
  const fs::path folder = fs::weakly_canonical(fs::absolute(source).parent_path());
  const fs::path path = folder / percent_decoded(uri->get<std::string>());
  if (!lies_inside(folder, path.string())) fail(file, "/buffers/0/uri", "leaves the scene's folder");
  std::vector<std::uint8_t> bytes;
  try {
    bytes = read_whole_file(path);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
  first.erase("uri");
  return bytes;
}

// A BIN chunk: length, type, and the data padded with zeros to 4 bytes.
std::vector<std::uint8_t> bin_chunk(const std::vector<std::uint8_t>& data) {
  const std::size_t padded = (data.size() + 3) / 4 * 4;
  std::vector<std::uint8_t> chunk(8 + padded, 0);
  for (int i = 0; i < 4; ++i) chunk[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(padded >> (8 * i));
  const char type[4] = {'B', 'I', 'N', '\0'};
  for (std::size_t i = 0; i < 4; ++i) chunk[4 + i] = static_cast<std::uint8_t>(type[i]);
  std::copy(data.begin(), data.end(), chunk.begin() + 8);
  return chunk;
}

// A GLB's BIN chunk written as a .gltf's buffer file beside the target, named after it.
PlannedFile plan_bin_file(ordered& root, const fs::path& target, std::span<const std::uint8_t> bin) {
  std::string name = target.stem().string();
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  name += ".bin";
  PlannedFile file = plan_file(fs::absolute(target).parent_path() / name, {bin.begin(), bin.end()}, "the scene's buffer");
  auto& buffers = root["buffers"];
  if (buffers.is_array() && !buffers.empty() && buffers[0].is_object()) buffers[0]["uri"] = name;
  return file;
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
  const bool glb_out = writes_glb(target, binary);
  std::vector<std::uint8_t> embedded;
  if (glb_out && !binary) embedded = take_first_buffer_file(root, source);
  // Everything that could refuse is checked before anything is written.
  std::vector<PlannedFile> beside = plan_copies(source, target, external_files(root, file));
  if (binary && !glb_out && !parts.bin.empty()) beside.push_back(plan_bin_file(root, target, parts.bin));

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
  if (glb_out && binary) {
    out = join_glb(root.dump(), parts.after_json);
  } else if (glb_out) {
    const std::vector<std::uint8_t> chunk = embedded.empty() ? std::vector<std::uint8_t>{} : bin_chunk(embedded);
    out = join_glb(root.dump(), chunk);
  } else if (binary) {
    const std::string json_text = root.dump(2) + "\n";
    out.assign(json_text.begin(), json_text.end());
  } else {
    // Keep the file's look: indented if it was written on several lines.
    const bool pretty = text.find('\n') != std::string_view::npos;
    const std::string json_text = root.dump(pretty ? 2 : -1) + (pretty ? "\n" : "");
    out.assign(json_text.begin(), json_text.end());
  }
  write_planned(beside);
  try {
    write_file_atomically(target, out);
  } catch (const std::runtime_error& e) {
    throw GltfError(e.what());
  }
}

}  // namespace sks::gltf

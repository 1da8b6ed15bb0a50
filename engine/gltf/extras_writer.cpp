#include "engine/gltf/extras_writer.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <span>

#include <nlohmann/json.hpp>

#include "engine/gltf/confined_files.hpp"
#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/json_span.hpp"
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
  std::vector<std::uint8_t> bytes = read_scene_file(path);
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

bool same_json(std::string_view a, std::string_view b) {
  try {
    return ordered::parse(a) == ordered::parse(b);
  } catch (const ordered::exception&) {
    return false;
  }
}

// The whitespace after the last line break in text[from, to), or nothing without a line break.
std::optional<std::string> line_indent(const std::string& text, std::size_t from, std::size_t to) {
  const std::size_t line = text.rfind('\n', to - 1);
  if (line == std::string::npos || line < from) return std::nullopt;
  return text.substr(line + 1, to - line - 1);
}

// `value_json` written as the members of `object` are: on one line when they are, otherwise
// indented one step (the file's own: the members' indent less the closing brace's) a level.
std::string styled(const std::string& text, JsonSpan object, const std::string& value_json) {
  const std::size_t first = text.find_first_not_of(" \t\r\n", object.begin + 1);
  const std::optional<std::string> members = line_indent(text, object.begin + 1, first);
  const std::optional<std::string> closing = line_indent(text, object.begin + 1, object.end - 1);
  if (!members || !closing || members->size() <= closing->size()) return ordered::parse(value_json).dump();
  std::string out = ordered::parse(value_json).dump(static_cast<int>(members->size() - closing->size()), (*members)[0]);
  for (std::size_t at = out.find('\n'); at != std::string::npos; at = out.find('\n', at + 1)) out.insert(at + 1, *members);
  return out;
}

// The node's JSON text with `edit` made in its extras; unchanged when the value is already there.
std::string with_extras_member(const std::string& node, const ExtrasEdit& edit, const std::string& file) {
  const std::string np = "/nodes/" + std::to_string(edit.node);
  const JsonSpan whole{0, node.size()};
  const std::optional<JsonSpan> extras = find_member(node, whole, "extras");
  if (!extras || node.compare(extras->begin, extras->end - extras->begin, "null") == 0)
    return with_member(node, whole, "extras", styled(node, whole, "{\"" + edit.key + "\": " + edit.json_value + "}"));
  if (node[extras->begin] != '{') fail(file, np + "/extras", "is not an object, so it cannot hold '" + edit.key + "'");
  const std::optional<JsonSpan> current = find_member(node, *extras, edit.key);
  if (current && same_json(std::string_view(node).substr(current->begin, current->end - current->begin), edit.json_value)) return node;
  return with_member(node, *extras, edit.key, styled(node, *extras, edit.json_value));
}

// `text` with the edits made and every other byte as it was: the file's indentation, key order
// and numbers as written survive a save, and a save that changes nothing changes no byte.
std::string spliced(std::string_view text, const std::vector<ExtrasEdit>& edits, const std::string& file) {
  const std::optional<JsonSpan> list = find_member(text, document_span(text), "nodes");
  if (!list || text[list->begin] != '[') fail(file, "/nodes", "missing or not an array");
  const std::vector<JsonSpan> nodes = array_elements(text, *list);
  std::map<std::uint32_t, std::vector<const ExtrasEdit*>> by_node;
  for (const ExtrasEdit& edit : edits) {
    if (edit.node >= nodes.size()) fail(file, "/nodes/" + std::to_string(edit.node), "no such node");
    by_node[edit.node].push_back(&edit);
  }
  std::string out;
  out.reserve(text.size() + 256 * by_node.size());
  std::size_t copied = 0;
  for (const auto& [n, node_edits] : by_node) {
    const JsonSpan span = nodes[n];
    if (text[span.begin] != '{') fail(file, "/nodes/" + std::to_string(n), "not an object");
    std::string node(text.substr(span.begin, span.end - span.begin));
    for (const ExtrasEdit* edit : node_edits) node = with_extras_member(node, *edit, file);
    out.append(text.substr(copied, span.begin - copied));
    out += node;
    copied = span.end;
  }
  out.append(text.substr(copied));
  return out;
}

}  // namespace

void write_extras(const fs::path& source, const fs::path& target, const std::vector<ExtrasEdit>& edits) {
  write_extras(source, read_scene_file(source), target, edits);
}

void write_extras(const fs::path& source, std::span<const std::uint8_t> bytes, const fs::path& target, const std::vector<ExtrasEdit>& edits) {
  const std::string file = source.string();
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
  if (glb_out == binary) {
    // The same container: the edits spliced into the text as it is (the buffers' URIs with it).
    const std::string edited = spliced(binary ? unpadded_json(text) : text, edits, file);
    const std::vector<PlannedFile> beside = plan_copies(source, target, external_files(root, file));
    std::vector<std::uint8_t> out;
    if (binary) out = join_glb(edited, parts.after_json);
    else out.assign(edited.begin(), edited.end());
    write_planned(beside);
    write_scene_file(target, out);
    return;
  }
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

  // Another container: the JSON is written anew (its key order kept), as the container's own
  // buffer moves between a BIN chunk and a file beside it.
  std::vector<std::uint8_t> out;
  if (glb_out) {
    const std::vector<std::uint8_t> chunk = embedded.empty() ? std::vector<std::uint8_t>{} : bin_chunk(embedded);
    out = join_glb(root.dump(), chunk);
  } else {
    const std::string json_text = root.dump(2) + "\n";
    out.assign(json_text.begin(), json_text.end());
  }
  write_planned(beside);
  write_scene_file(target, out);
}

}  // namespace sks::gltf

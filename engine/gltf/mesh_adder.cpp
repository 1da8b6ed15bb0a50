#include "engine/gltf/mesh_adder.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <optional>
#include <span>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "engine/gltf/glb_container.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/json_span.hpp"
#include "engine/gltf/scene_files.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;
using ordered = nlohmann::ordered_json;

constexpr int gl_float = 5126, gl_unsigned_int = 5125, gl_array_buffer = 34962, gl_element_array_buffer = 34963;

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) | (i + 1 < bytes.size() ? std::uint32_t{bytes[i + 1]} << 8 : 0u) |
                            (i + 2 < bytes.size() ? std::uint32_t{bytes[i + 2]} : 0u);
    out += digits[(n >> 18) & 63];
    out += digits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

// glTF's byte order is little-endian, as is every machine this builds for.
template <class T>
void append(std::vector<std::uint8_t>& out, const T& value) {
  static_assert(std::endian::native == std::endian::little);
  const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

void check_mesh(const AddedMesh& mesh, const std::string& file) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) fail(file, "", "the added mesh has no whole triangles");
  if (mesh.normals.size() != mesh.positions.size()) fail(file, "", "the added mesh has a normal for some vertices only");
  const std::uint32_t last = *std::max_element(mesh.indices.begin(), mesh.indices.end());
  if (last >= mesh.positions.size()) fail(file, "", "the added mesh's triangles use vertices it does not have");
  if (mesh.positions.size() > std::numeric_limits<std::uint32_t>::max() / 4) fail(file, "", "the added mesh is too large");
}

// The members to add, each a JSON value: the buffer, its three views, three accessors, the mesh.
struct Added {
  ordered buffer, views, accessors, material, mesh, node;
};

Added describe(const AddedMesh& mesh, std::size_t buffer, std::size_t view, std::size_t accessor, std::size_t material,
               std::size_t mesh_index) {
  std::vector<std::uint8_t> data;
  for (const glm::vec3& p : mesh.positions) append(data, p.x), append(data, p.y), append(data, p.z);
  const std::size_t normals_at = data.size();
  for (const glm::vec3& n : mesh.normals) append(data, n.x), append(data, n.y), append(data, n.z);
  const std::size_t indices_at = data.size();
  for (const std::uint32_t i : mesh.indices) append(data, i);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  Added a;
  a.buffer = {{"byteLength", data.size()}, {"uri", "data:application/octet-stream;base64," + base64(data)}};
  a.views = ordered::array({{{"buffer", buffer}, {"byteOffset", 0}, {"byteLength", normals_at}, {"target", gl_array_buffer}},
                            {{"buffer", buffer}, {"byteOffset", normals_at}, {"byteLength", indices_at - normals_at}, {"target", gl_array_buffer}},
                            {{"buffer", buffer}, {"byteOffset", indices_at}, {"byteLength", data.size() - indices_at}, {"target", gl_element_array_buffer}}});
  const std::size_t n = mesh.positions.size();
  a.accessors = ordered::array({{{"bufferView", view}, {"componentType", gl_float}, {"count", n}, {"type", "VEC3"},
                                 {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}},
                                {{"bufferView", view + 1}, {"componentType", gl_float}, {"count", n}, {"type", "VEC3"}},
                                {{"bufferView", view + 2}, {"componentType", gl_unsigned_int}, {"count", mesh.indices.size()}, {"type", "SCALAR"}}});
  const glm::vec4 c = mesh.base_color;
  a.material = {{"name", mesh.name},
                {"pbrMetallicRoughness", {{"baseColorFactor", {c.x, c.y, c.z, c.w}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.9}}}};
  a.mesh = {{"name", mesh.name},
            {"primitives", ordered::array({{{"attributes", {{"POSITION", accessor}, {"NORMAL", accessor + 1}}},
                                             {"indices", accessor + 2},
                                             {"material", material}}})}};
  a.node = {{"name", mesh.name}, {"mesh", mesh_index}, {"translation", {mesh.translation.x, mesh.translation.y, mesh.translation.z}},
            {"extras", ordered::parse(mesh.extras_json)}};
  return a;
}

std::size_t count_of(const ordered& root, const char* list) {
  const auto it = root.find(list);
  return it != root.end() && it->is_array() ? it->size() : 0;
}

// `text` with `values` appended to the root's array `list` (made when the file has none).
std::string appended(const std::string& text, const char* list, const std::vector<std::string>& values) {
  const JsonSpan root = document_span(text);
  std::string joined;
  for (const std::string& v : values) joined += (joined.empty() ? "" : ", ") + v;
  const std::optional<JsonSpan> array = find_member(text, root, list);
  if (!array) return with_member(text, root, list, "[" + joined + "]");
  const std::vector<JsonSpan> elements = array_elements(text, *array);
  const std::size_t at = elements.empty() ? array->begin + 1 : elements.back().end;
  return text.substr(0, at) + (elements.empty() ? "" : ", ") + joined + text.substr(at);
}

// `text` with `node` put in the root nodes of scene `scene`.
std::string in_scene(const std::string& text, std::size_t scene, std::size_t node, const std::string& file) {
  const std::optional<JsonSpan> scenes = find_member(text, document_span(text), "scenes");
  const std::vector<JsonSpan> list = array_elements(text, *scenes);
  const JsonSpan s = list[scene];
  const std::optional<JsonSpan> nodes = find_member(text, s, "nodes");
  if (!nodes) return with_member(text, s, "nodes", "[" + std::to_string(node) + "]");
  if (text[nodes->begin] != '[') fail(file, "/scenes/" + std::to_string(scene) + "/nodes", "not an array");
  const std::vector<JsonSpan> elements = array_elements(text, *nodes);
  const std::size_t at = elements.empty() ? nodes->begin + 1 : elements.back().end;
  return text.substr(0, at) + (elements.empty() ? "" : ", ") + std::to_string(node) + text.substr(at);
}

}  // namespace

namespace {

// A file's JSON, parsed and checked for what adding a mesh needs.
struct OpenedFile {
  bool binary = false;
  GlbParts parts;
  std::string text;
  ordered root;
  std::size_t scene = 0;
};

OpenedFile open_for_mesh(std::span<const std::uint8_t> bytes, const std::string& file, const AddedMesh& mesh) {
  OpenedFile f;
  f.binary = looks_like_glb(bytes);
  if (f.binary) f.parts = split_glb(bytes, file);
  f.text = std::string(f.binary ? unpadded_json(f.parts.json) : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  try {
    f.root = ordered::parse(f.text);
  } catch (const ordered::parse_error& e) {
    fail(file, "byte " + std::to_string(e.byte), "not valid JSON");
  } catch (const ordered::exception& e) {
    fail(file, "", std::string("unreadable JSON: ") + e.what());  // a number too large for a double, for one
  }
  if (!f.root.is_object()) fail(file, "", "not a JSON object");
  check_mesh(mesh, file);
  if (count_of(f.root, "scenes") == 0) fail(file, "/scenes", "there is no scene to add the building to");
  f.scene = f.root.contains("scene") && f.root["scene"].is_number_unsigned() ? f.root["scene"].get<std::size_t>() : 0;
  if (f.scene >= count_of(f.root, "scenes") || !f.root["scenes"][f.scene].is_object()) fail(file, "/scene", "names no scene of the file");
  for (const char* list : {"buffers", "bufferViews", "accessors", "materials", "meshes", "nodes"})
    if (f.root.contains(list) && !f.root[list].is_array()) fail(file, std::string("/") + list, "not an array");
  return f;
}

// The file's text with the mesh's buffer, views, accessors, material and mesh appended.
std::string with_mesh_lists(const OpenedFile& f, const Added& a) {
  std::string edited = appended(f.text, "buffers", {a.buffer.dump()});
  std::vector<std::string> views, accessors;
  for (const ordered& v : a.views) views.push_back(v.dump());
  for (const ordered& v : a.accessors) accessors.push_back(v.dump());
  edited = appended(edited, "bufferViews", views);
  edited = appended(edited, "accessors", accessors);
  edited = appended(edited, "materials", {a.material.dump()});
  return appended(edited, "meshes", {a.mesh.dump()});
}

ordered parsed_or_null(const std::string& text) {
  try {
    return ordered::parse(text);
  } catch (const ordered::exception&) {
    return nullptr;
  }
}

AddedNode finished(const OpenedFile& f, const std::string& edited, std::size_t node, const std::string& file) {
  AddedNode out{static_cast<std::uint32_t>(node), {}, external_files(f.root, file)};
  if (f.binary) out.bytes = join_glb(edited, f.parts.after_json);
  else out.bytes.assign(edited.begin(), edited.end());
  return out;
}

Added described(const OpenedFile& f, const AddedMesh& mesh) {
  return describe(mesh, count_of(f.root, "buffers"), count_of(f.root, "bufferViews"), count_of(f.root, "accessors"),
                  count_of(f.root, "materials"), count_of(f.root, "meshes"));
}

}  // namespace

AddedNode with_mesh_node(std::span<const std::uint8_t> bytes, const std::string& file, const AddedMesh& mesh) {
  const OpenedFile f = open_for_mesh(bytes, file, mesh);
  const std::size_t node = count_of(f.root, "nodes");
  const Added a = described(f, mesh);
  std::string edited = appended(with_mesh_lists(f, a), "nodes", {a.node.dump()});
  edited = in_scene(edited, f.scene, node, file);
  // What is written must read again as the file with one more node in its scene (a name written
  // with escapes is not found as written, and such a file is refused rather than written wrong).
  const ordered after = parsed_or_null(edited);
  const bool whole = after.is_object() && count_of(after, "nodes") == node + 1 && count_of(after, "meshes") == count_of(f.root, "meshes") + 1 &&
                     after["scenes"][f.scene].contains("nodes") && after["scenes"][f.scene]["nodes"].is_array() &&
                     !after["scenes"][f.scene]["nodes"].empty() && after["scenes"][f.scene]["nodes"].back() == node;
  if (!whole) fail(file, "", "its JSON, as written, cannot take the building (names written with escapes?)");
  return finished(f, edited, node, file);
}

AddedNode with_mesh_replaced(std::span<const std::uint8_t> bytes, const std::string& file, std::uint32_t node, const AddedMesh& mesh) {
  const OpenedFile f = open_for_mesh(bytes, file, mesh);
  const std::string pointer = "/nodes/" + std::to_string(node);
  if (node >= count_of(f.root, "nodes") || !f.root["nodes"][node].is_object()) fail(file, pointer, "no such node to give the new shape");
  const std::size_t mesh_index = count_of(f.root, "meshes");
  const std::string lists = with_mesh_lists(f, described(f, mesh));
  const std::optional<JsonSpan> nodes = find_member(lists, document_span(lists), "nodes");
  const std::string edited = with_member(lists, array_elements(lists, *nodes)[node], "mesh", std::to_string(mesh_index));
  const ordered after = parsed_or_null(edited);
  const bool whole = after.is_object() && count_of(after, "nodes") == count_of(f.root, "nodes") && count_of(after, "meshes") == mesh_index + 1 &&
                     after["nodes"][node].value("mesh", ordered()) == mesh_index;
  if (!whole) fail(file, pointer, "its JSON, as written, cannot take the new shape (names written with escapes?)");
  return finished(f, edited, node, file);
}

std::uint32_t add_mesh_node(const fs::path& source, const fs::path& target, const AddedMesh& mesh) {
  const std::vector<std::uint8_t> bytes = read_scene_file(source);
  const std::string extension = lowercase_extension(target);
  const bool binary = looks_like_glb(bytes);
  if ((extension == ".glb" && !binary) || (extension == ".gltf" && binary))
    fail(target.string(), "", std::string("a building is added into the same kind of file as the site (") + (binary ? ".glb" : ".gltf") + ")");
  const AddedNode added = with_mesh_node(bytes, source.string(), mesh);
  write_planned(plan_copies(source, target, added.external_files));
  write_scene_file(target, added.bytes);
  return added.node;
}

}  // namespace sks::gltf

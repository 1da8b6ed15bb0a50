#pragma once
// What the glTF loader hands over: the nodes of the shown scene in document order, each with its
// composed world transform and, where it has them, its mesh's triangles (shared), its camera, its
// punctual light and its `extras` as JSON text; the file's materials and its images still
// encoded (decoding is a renderer's business); warnings about what could not be used. Plain data;
// knows nothing of buildings.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace sks::gltf {

enum class AlphaMode : std::uint8_t { opaque, mask, blend };

// A material's use of a texture: which of the file's images, how it repeats (GL wrap enums, as
// glTF samplers give them) and how KHR_texture_transform moves its coordinates (offset, then
// rotation anticlockwise in radians, then scale, applied to TEXCOORD_0 as the extension says).
struct TextureUse {
  std::int32_t image = -1;  // into Scene::images; -1: none
  std::uint16_t wrap_s = 10497;  // GL_REPEAT
  std::uint16_t wrap_t = 10497;
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;
  glm::vec2 scale{1.0f};
};

// glTF metallic-roughness, as much of it as the presentation draws. Colours linear.
struct Material {
  std::string name;
  glm::vec4 base_color{1.0f};
  TextureUse base_color_texture;
  glm::vec3 emissive{0.0f};  // emissiveFactor times KHR_materials_emissive_strength
  TextureUse emissive_texture;
  TextureUse normal_texture;  // tangent-space normals, +x along TEXCOORD_0's u, +y up the image
  float normal_scale = 1.0f;  // the normals' x and y scaled by it
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
};

// An image as the file holds it (PNG, JPEG, ...), from a buffer view, a data: URI or a file
// beside the glTF. `encoded` is empty when it could not be read (a warning says why).
struct Image {
  std::string name;
  std::string pointer;  // "/images/N", for messages about it
  std::vector<std::uint8_t> encoded;
};

// The triangles of consecutive primitives that share a material.
struct MeshPart {
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;
  std::int32_t material = -1;  // into Scene::materials; -1: glTF's default material
};

// A mesh's triangles in its own space, counter-clockwise seen from the front once placed: read
// once for all the nodes that place it without mirroring, and once more, its winding flipped, for
// those whose transform mirrors it. Metres, y up, as glTF.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec2> uvs;          // TEXCOORD_0, one per position; empty when no primitive has them
  std::vector<std::uint32_t> indices;  // three per triangle, each below positions.size()
  std::vector<MeshPart> parts;         // cover `indices` in order
  glm::vec3 lo{std::numeric_limits<float>::max()};     // the box around `positions`
  glm::vec3 hi{std::numeric_limits<float>::lowest()};  // (lo > hi when there are none)
};

struct Camera {
  bool orthographic = false;
  double yfov = 0.8;          // perspective: vertical field of view, radians
  double aspect_ratio = 0.0;  // 0: not given, use the viewport's
  double xmag = 1.0;          // orthographic half extents
  double ymag = 1.0;
  double znear = 0.1;
  double zfar = 0.0;          // 0: infinite (perspective only)
};

struct Light {
  enum class Type : std::uint8_t { directional, point, spot };
  Type type = Type::directional;
  glm::dvec3 color{1.0};
  double intensity = 1.0;  // lux for directional lights
};

struct Node {
  std::uint32_t index = 0;  // in the file's `nodes` array
  // EXT_mesh_gpu_instancing: 1, 2, ... for each instance of the node's mesh (each a Node of the
  // same index, the first holding its camera, light and extras); 0 for a node drawn once.
  std::uint32_t instance = 0;
  std::string name;
  glm::dmat4 world{1.0};    // parent transforms composed with the node's own
  std::shared_ptr<const TriangleMesh> mesh;  // null: no mesh; shared by the nodes that place it alike
  std::optional<Camera> camera;
  std::optional<Light> light;
  std::string extras_json;  // the node's `extras` as JSON text; empty when it has none
};

struct Scene {
  std::size_t file_node_count = 0;   // every node in the file, shown or not
  std::size_t file_light_count = 0;  // KHR_lights_punctual lights in the file
  std::vector<Node> nodes;           // the shown scene's nodes, by index
  std::string extras_json;           // the shown scene's own `extras` as JSON text; empty when none
  std::string extras_pointer;        // where they are: "/scenes/N/extras"
  std::vector<Material> materials;   // the file's, by index
  std::vector<Image> images;         // the file's, by index
  // What the file asks for that is drawn without: "file: /pointer: what", in file order.
  std::vector<std::string> warnings;
};

}  // namespace sks::gltf

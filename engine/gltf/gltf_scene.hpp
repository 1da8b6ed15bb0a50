#pragma once
// What the glTF loader hands over: the nodes of the shown scene in document order, each with its
// composed world transform and, where it has them, its triangles in world space, its camera, its
// punctual light and its `extras` as JSON text. Plain data; knows nothing of buildings.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace sks::gltf {

// World-space triangles, counter-clockwise seen from the front (a mirroring transform has been
// undone by flipping the winding). Metres, y up, as glTF.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;  // three per triangle, each below positions.size()
  glm::vec4 base_color{1.0f};          // the first primitive's material (linear), white without one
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
  std::string name;
  glm::dmat4 world{1.0};    // parent transforms composed with the node's own
  std::optional<TriangleMesh> mesh;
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
};

}  // namespace sks::gltf

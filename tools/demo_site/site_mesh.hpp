#pragma once
// Meshes of the demo site, built from + - * / and sqrt only (sines from a fixed series), so the
// generated glTF is the same byte for byte with any compiler and maths library.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace sks::demo_site {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint16_t> indices;

  void append(const Mesh& other, glm::vec3 offset);
};

// sin and cos of `turns` of a full circle, by a fixed Taylor series.
double turn_sin(double turns);
double turn_cos(double turns);

// A flat-shaded tower of width (x) by depth (z) and `height`, base centred on the origin; each
// side is split into `rings` bands up the height and `columns` across, so it bends smoothly.
Mesh box_tower(float width, float depth, float height, int rings, int columns);

// A round tower of `radius`, smooth sides of `segments` facets and `rings` bands, with a roof.
Mesh round_tower(float radius, float height, int segments, int rings);

// A flat, upward-facing ellipse (x radius, z radius) at height y.
Mesh disc(float rx, float rz, float y, int segments);

// A flat, upward-facing rectangle centred on the origin at height y.
Mesh quad(float width, float depth, float y);

// A tree: a square trunk and a cone of `sides` facets.
Mesh tree(float height, float crown_radius, int sides);

}  // namespace sks::demo_site

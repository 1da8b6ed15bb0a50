#pragma once
// Meshes of the demo site, built from + - * / and sqrt only (sines from a fixed series), so the
// generated glTF is the same byte for byte with any compiler and maths library.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace sks::demo_site {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;  // one per position
  std::vector<std::uint16_t> indices;

  void append(const Mesh& other, glm::vec3 offset);
};

// sin and cos of `turns` of a full circle, by a fixed Taylor series.
double turn_sin(double turns);
double turn_cos(double turns);

// The four sides of a flat-shaded tower of width (x) by depth (z) and `height`, base centred on
// the origin; each side is split into `rings` bands up the height and `columns` across, so it
// bends smoothly. Texture coordinates count facade repeats (site_textures.hpp): whole bays across
// each side, whole storeys up, the top storey at the image's top.
Mesh box_walls(float width, float depth, float height, int rings, int columns);
// Its flat roof, `columns` by `columns`; texture coordinates in 4 m units.
Mesh box_roof(float width, float depth, float height, int columns);
// Both.
Mesh box_tower(float width, float depth, float height, int rings, int columns);

// The smooth side of a round tower of `radius`: `segments` facets, `rings` bands; texture
// coordinates count curtain-wall repeats (1.5 m panels, storeys).
Mesh round_walls(float radius, float height, int segments, int rings);

// A flat, upward-facing ellipse (x radius, z radius) at height y; texture coordinates in 4 m units.
Mesh disc(float rx, float rz, float y, int segments);

// A flat, upward-facing rectangle centred on the origin at height y; its texture coordinates run
// from 0 to `uv_extent` (the image's top at the north, -z).
Mesh quad(float width, float depth, float y, glm::vec2 uv_extent = {1.0f, 1.0f});

// A tree's square trunk, a third of its height.
Mesh tree_trunk(float height);
// Its crown: a cone of `sides` facets from the trunk's top.
Mesh tree_crown(float height, float crown_radius, int sides);

}  // namespace sks::demo_site

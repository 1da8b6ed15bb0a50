#pragma once
// Geometry as the scene file holds it: a mesh's triangles in its own space, counter-clockwise from
// the front, with per-vertex normals and texture coordinates, in parts that each have a material
// (glTF metallic-roughness as far as the presentation draws it). A MeshShape is made once per mesh
// of the file and shared, never changed, by every node that uses it (components/scene_mesh.hpp
// places it in the world). Images are shared, still encoded, and hashed by their content hash,
// not byte by byte: they change the pixels, never the simulation.

#include <cstdint>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/ecs/fields.hpp"

namespace sks {

// An image file's bytes (PNG, JPEG, ...) as the scene file held them.
struct EncodedImage {
  std::string name;  // for messages: "demo_site.gltf /images/0 (facade.png)"
  std::vector<std::uint8_t> bytes;
};

struct SurfaceTexture {
  std::shared_ptr<const EncodedImage> image;  // null: no texture
  std::uint64_t image_hash = 0;               // content_hash of image->bytes
  std::uint16_t wrap_s = 10497;               // GL_REPEAT, GL_CLAMP_TO_EDGE or GL_MIRRORED_REPEAT
  std::uint16_t wrap_t = 10497;
  // KHR_texture_transform: texture coordinates scaled, rotated (radians) and offset, in that order.
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;
  glm::vec2 scale{1.0f};

  static constexpr auto fields() {
    return std::make_tuple(&SurfaceTexture::image_hash, &SurfaceTexture::wrap_s, &SurfaceTexture::wrap_t, &SurfaceTexture::offset,
                           &SurfaceTexture::rotation, &SurfaceTexture::scale);
  }
};

enum class SurfaceAlpha : std::uint8_t { opaque, mask, blend };

struct SurfaceMaterial {
  glm::vec4 base_color{1.0f};  // linear RGBA, times base_color_texture
  SurfaceTexture base_color_texture;
  glm::vec3 emissive{0.0f};    // linear, times emissive_texture
  SurfaceTexture emissive_texture;
  SurfaceTexture normal_texture;  // tangent space (glTF's: +x along u, +y up the image), not sRGB
  float normal_scale = 1.0f;
  SurfaceAlpha alpha = SurfaceAlpha::opaque;
  float alpha_cutoff = 0.5f;   // SurfaceAlpha::mask only
  bool double_sided = false;

  static constexpr auto fields() {
    return std::make_tuple(&SurfaceMaterial::base_color, &SurfaceMaterial::base_color_texture, &SurfaceMaterial::emissive,
                           &SurfaceMaterial::emissive_texture, &SurfaceMaterial::normal_texture, &SurfaceMaterial::normal_scale,
                           &SurfaceMaterial::alpha, &SurfaceMaterial::alpha_cutoff, &SurfaceMaterial::double_sided);
  }
};

// A run of the mesh's indices drawn with one material.
struct SurfacePart {
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;
  SurfaceMaterial material;

  static constexpr auto fields() {
    return std::make_tuple(&SurfacePart::first_index, &SurfacePart::index_count, &SurfacePart::material);
  }
};

struct MeshShape {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // per vertex, unit (engine/core/vertex_normals.hpp)
  std::vector<glm::vec2> uvs;          // per vertex, or empty: no texture coordinates
  std::vector<std::uint32_t> indices;  // three per triangle
  std::vector<SurfacePart> parts;      // consecutive, covering `indices`; empty: one white opaque part

  std::size_t triangle_count() const { return indices.size() / 3; }
  // The material of the first part (the default white one without parts).
  const SurfaceMaterial& first_material() const {
    static const SurfaceMaterial white;
    return parts.empty() ? white : parts.front().material;
  }

  static constexpr auto fields() {
    return std::make_tuple(&MeshShape::positions, &MeshShape::normals, &MeshShape::uvs, &MeshShape::indices, &MeshShape::parts);
  }
};

// The state hash of a shape's every field: computed once when it is placed, so that a World of
// many nodes sharing a shape hashes its geometry once, not once per node and tick.
inline std::uint64_t shape_hash(const MeshShape& shape) {
  StateHasher h;
  ecs::hash_value(h, shape);
  return h.finish();
}

// An untextured opaque material of one colour (linear RGBA).
inline SurfaceMaterial plain_material(glm::vec4 base_color) {
  SurfaceMaterial material;
  material.base_color = base_color;
  return material;
}

// One part over all of `mesh`'s indices in `material`.
inline void paint_whole(MeshShape& mesh, const SurfaceMaterial& material) {
  mesh.parts = {SurfacePart{0, static_cast<std::uint32_t>(mesh.indices.size()), material}};
}

}  // namespace sks

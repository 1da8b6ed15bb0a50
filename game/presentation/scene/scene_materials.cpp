#include "game/presentation/scene/scene_materials.hpp"

#include "engine/core/content_hash.hpp"

namespace sks::game {

namespace {

SurfaceAlpha surface_alpha(gltf::AlphaMode mode) {
  switch (mode) {
    case gltf::AlphaMode::mask: return SurfaceAlpha::mask;
    case gltf::AlphaMode::blend: return SurfaceAlpha::blend;
    case gltf::AlphaMode::opaque: break;
  }
  return SurfaceAlpha::opaque;
}

struct SharedImage {
  std::shared_ptr<const EncodedImage> image;
  std::uint64_t hash = 0;
};

SurfaceTexture surface_texture(const gltf::TextureUse& use, const std::vector<SharedImage>& images) {
  SurfaceTexture out;
  if (use.image < 0 || static_cast<std::size_t>(use.image) >= images.size()) return out;
  const SharedImage& shared = images[static_cast<std::size_t>(use.image)];
  if (shared.image == nullptr) return out;  // unreadable: the loader has warned
  out.image = shared.image;
  out.image_hash = shared.hash;
  out.wrap_s = use.wrap_s;
  out.wrap_t = use.wrap_t;
  out.offset = use.offset;
  out.rotation = use.rotation;
  out.scale = use.scale;
  return out;
}

}  // namespace

SceneMaterials::SceneMaterials(const gltf::Scene& scene, const std::string& file) {
  std::vector<SharedImage> images;
  images.reserve(scene.images.size());
  for (const gltf::Image& image : scene.images) {
    SharedImage shared;
    if (!image.encoded.empty()) {
      auto encoded = std::make_shared<EncodedImage>();
      encoded->name = file + " " + image.pointer + (image.name.empty() ? "" : " (" + image.name + ")");
      encoded->bytes = image.encoded;
      shared.hash = content_hash(encoded->bytes);
      shared.image = std::move(encoded);
    }
    images.push_back(std::move(shared));
  }
  materials_.reserve(scene.materials.size());
  for (const gltf::Material& m : scene.materials) {
    SurfaceMaterial out;
    out.base_color = m.base_color;
    out.base_color_texture = surface_texture(m.base_color_texture, images);
    out.emissive = m.emissive;
    out.emissive_texture = surface_texture(m.emissive_texture, images);
    out.normal_texture = surface_texture(m.normal_texture, images);
    out.normal_scale = m.normal_scale;
    out.alpha = surface_alpha(m.alpha_mode);
    out.alpha_cutoff = m.alpha_cutoff;
    out.double_sided = m.double_sided;
    materials_.push_back(std::move(out));
  }
}

const SurfaceMaterial& SceneMaterials::material(std::int32_t index) const {
  if (index < 0 || static_cast<std::size_t>(index) >= materials_.size()) return default_material_;
  return materials_[static_cast<std::size_t>(index)];
}

std::vector<SurfacePart> SceneMaterials::parts(const std::vector<gltf::MeshPart>& mesh_parts) const {
  std::vector<SurfacePart> out;
  out.reserve(mesh_parts.size());
  for (const gltf::MeshPart& p : mesh_parts) out.push_back(SurfacePart{p.first_index, p.index_count, material(p.material)});
  return out;
}

}  // namespace sks::game

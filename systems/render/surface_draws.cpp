#include "systems/render/surface_draws.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

namespace sks::render {

SurfaceDraws surface_draws(const std::vector<std::unique_ptr<SceneMeshBuffers::Mesh>>& meshes, glm::vec3 camera) {
  SurfaceDraws draws;
  for (const auto& mesh : meshes)
    for (const SurfacePart& part : mesh->parts) {
      if (part.index_count == 0) continue;
      const PartDraw draw{mesh.get(), &part};
      switch (part.material.alpha) {
        case SurfaceAlpha::opaque: draws.opaque.push_back(draw); break;
        case SurfaceAlpha::mask: draws.cutout.push_back(draw); break;
        case SurfaceAlpha::blend: draws.see_through.push_back(draw); break;
      }
    }
  std::stable_sort(draws.see_through.begin(), draws.see_through.end(), [&](const PartDraw& a, const PartDraw& b) {
    return glm::distance(a.mesh->centre, camera) > glm::distance(b.mesh->centre, camera);
  });
  return draws;
}

}  // namespace sks::render

#include "systems/render/surface_draws.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace sks::render {

namespace {

using Mesh = SceneMeshBuffers::Mesh;

// Thin against its width: a tenth of its smaller horizontal half size at most.
bool is_ground_cover(const Mesh& mesh) {
  return mesh.half_size.y <= 0.1f * std::min(mesh.half_size.x, mesh.half_size.z);
}

// From `camera` to the nearest point of the mesh's bounds (0 inside them).
float distance_to_bounds(const Mesh& mesh, glm::vec3 camera) {
  const glm::vec3 outside = glm::max(glm::abs(camera - mesh.centre) - mesh.half_size, glm::vec3(0.0f));
  return glm::length(outside);
}

// Each shape's part where its nearest copy first comes, its copies near to far after it.
void copies_together(std::vector<PartDraw>::iterator begin, std::vector<PartDraw>::iterator end) {
  std::map<std::pair<const SceneMeshBuffers::Geometry*, const SurfacePart*>, std::size_t> first_seen;
  std::vector<std::size_t> group(static_cast<std::size_t>(end - begin));
  for (auto it = begin; it != end; ++it)
    group[static_cast<std::size_t>(it - begin)] = first_seen.try_emplace({&it->mesh->drawn(), it->part}, first_seen.size()).first->second;
  std::vector<std::size_t> order(group.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return group[a] < group[b]; });
  std::vector<PartDraw> sorted;
  sorted.reserve(order.size());
  for (const std::size_t i : order) sorted.push_back(begin[static_cast<std::ptrdiff_t>(i)]);
  std::copy(sorted.begin(), sorted.end(), begin);
}

void near_to_far_then_ground_cover(std::vector<PartDraw>& draws, glm::vec3 camera) {
  std::stable_sort(draws.begin(), draws.end(), [&](const PartDraw& a, const PartDraw& b) {
    const bool a_cover = is_ground_cover(*a.mesh), b_cover = is_ground_cover(*b.mesh);
    if (a_cover || b_cover) return !a_cover && b_cover;
    return distance_to_bounds(*a.mesh, camera) < distance_to_bounds(*b.mesh, camera);
  });
  const auto cover = std::find_if(draws.begin(), draws.end(), [](const PartDraw& d) { return is_ground_cover(*d.mesh); });
  copies_together(draws.begin(), cover);
}

}  // namespace

SurfaceDraws surface_draws(const std::vector<std::unique_ptr<SceneMeshBuffers::Mesh>>& meshes, glm::vec3 camera,
                           const glm::mat4* view_projection) {
  SurfaceDraws draws;
  for (const auto& mesh : meshes) {
    if (view_projection != nullptr && !may_be_seen(mesh->centre, mesh->half_size, *view_projection)) continue;
    for (const SurfacePart& part : mesh->parts()) {
      if (part.index_count == 0) continue;
      const PartDraw draw{mesh.get(), &part};
      switch (part.material.alpha) {
        case SurfaceAlpha::opaque: draws.opaque.push_back(draw); break;
        case SurfaceAlpha::mask: draws.cutout.push_back(draw); break;
        case SurfaceAlpha::blend: draws.see_through.push_back(draw); break;
      }
    }
  }
  near_to_far_then_ground_cover(draws.opaque, camera);
  near_to_far_then_ground_cover(draws.cutout, camera);
  std::stable_sort(draws.see_through.begin(), draws.see_through.end(), [&](const PartDraw& a, const PartDraw& b) {
    return glm::distance(a.mesh->centre, camera) > glm::distance(b.mesh->centre, camera);
  });
  return draws;
}

}  // namespace sks::render

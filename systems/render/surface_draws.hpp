#pragma once
// The order the scene's surface parts are drawn in: opaque ones first (no blending, no alpha
// test, so the early depth test culls what is hidden), then cut-outs (MASK: alpha-tested), then
// see-through ones (BLEND) from the farthest to the nearest, over everything else. Opaque and
// cut-out parts go from the nearest to the farthest, so that what is hidden is culled before it
// is shaded, the copies of one shape's part together (from where the nearest of them is, so that
// they make one instanced draw: systems/render/instanced_draws.hpp), and flat ground cover
// (lawns, courts, water: thin and wide) after the rest in the scene's own order, since it covers
// much of the picture and hides little of it, and its coplanar layers must keep the order they
// were made in.

#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "engine/core/view_volume.hpp"
#include "systems/render/scene_mesh_buffers.hpp"

namespace sks::render {

struct PartDraw {
  const SceneMeshBuffers::Mesh* mesh = nullptr;
  const SurfacePart* part = nullptr;
};

struct SurfaceDraws {
  std::vector<PartDraw> opaque;       // near to far, then ground cover
  std::vector<PartDraw> cutout;       // the same
  std::vector<PartDraw> see_through;  // back to front from `camera`
};

// Ties in distance keep the meshes' order, so the same World gives the same picture. With
// `view_projection`, meshes whose bounds lie wholly outside that view are left out.
SurfaceDraws surface_draws(const std::vector<std::unique_ptr<SceneMeshBuffers::Mesh>>& meshes, glm::vec3 camera,
                           const glm::mat4* view_projection = nullptr);

}  // namespace sks::render

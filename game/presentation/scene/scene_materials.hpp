#pragma once
// A loaded glTF's materials as SceneMesh parts: each image becomes one shared EncodedImage (so a
// texture used by many buildings is decoded and uploaded once), each material a SurfaceMaterial
// whose textures point at them.

#include <memory>
#include <string>
#include <vector>

#include "components/scene_mesh.hpp"
#include "engine/gltf/gltf_scene.hpp"

namespace sks::game {

class SceneMaterials {
 public:
  // `file` names the scene in image names ("site.gltf /images/2 (facade.png)").
  SceneMaterials(const gltf::Scene& scene, const std::string& file);

  // The material of the file's material `index` (-1: glTF's default, opaque white).
  const SurfaceMaterial& material(std::int32_t index) const;
  std::vector<SurfacePart> parts(const std::vector<gltf::MeshPart>& mesh_parts) const;

 private:
  std::vector<SurfaceMaterial> materials_;
  SurfaceMaterial default_material_;
};

}  // namespace sks::game

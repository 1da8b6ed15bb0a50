#include "game/presentation/scene/scene_notices.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include <glm/mat4x4.hpp>

#include "engine/core/view_volume.hpp"
#include "game/presentation/scene/auto_framing.hpp"

namespace sks::game {

namespace {

struct Box {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{-std::numeric_limits<float>::max()};
};

Box bounds(const SceneMesh& mesh) { return mesh.empty() ? Box{} : Box{mesh.lo, mesh.hi}; }

// At the camera's own aspect ratio, or a 16:9 picture where the file gives none.
glm::mat4 view_projection(const Viewpoint& v) {
  return projection_matrix(v, v.aspect_ratio > 0.0f ? v.aspect_ratio : 16.0f / 9.0f) * view_matrix(v);
}

}  // namespace

std::vector<std::string> scene_notices(const PresentationScene& scene, const std::string& file) {
  std::vector<std::string> notices;
  const auto say = [&](const std::string& what) { notices.push_back(file + ": " + what); };
  if (scene.file_node_count == 0) {
    say("the file has no nodes: there is nothing to present");
    return notices;
  }
  if (scene.shown_node_count == 0) {
    say("the shown scene holds none of the file's " + std::to_string(scene.file_node_count) + " nodes: there is nothing to present");
    return notices;
  }
  if (scene.buildings.empty() && scene.scenery.empty()) {
    say("no node of the shown scene has a mesh: there is nothing to present");
    return notices;
  }
  if (scene.buildings.empty())
    say("no buildings: all " + std::to_string(scene.scenery.size()) +
        " meshes are scenery (by their names or extras.sketchstage.role), so nothing can be selected or deformed");
  std::vector<Box> boxes;
  for (const SceneBuilding& b : scene.buildings) boxes.push_back(bounds(b.mesh));
  for (const SceneScenery& s : scene.scenery) boxes.push_back(bounds(s.mesh));
  for (const Viewpoint& v : scene.viewpoints) {
    if (v.node == framed_viewpoint_node) continue;  // framed on the site
    const glm::mat4 vp = view_projection(v);
    if (std::none_of(boxes.begin(), boxes.end(), [&](const Box& b) { return may_be_seen(0.5f * (b.lo + b.hi), 0.5f * (b.hi - b.lo), vp); }))
      say("/nodes/" + std::to_string(v.node) + (v.name.empty() ? "" : " \"" + v.name + "\"") + ": this camera sees none of the site");
  }
  return notices;
}

std::vector<std::string> print_scene_warnings(const PresentationScene& scene, const std::string& file) {
  std::vector<std::string> notices = scene_notices(scene, file);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  for (const std::string& n : notices) std::fprintf(stderr, "warning: %s\n", n.c_str());
  return notices;
}

}  // namespace sks::game

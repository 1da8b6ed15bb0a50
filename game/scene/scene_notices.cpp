#include "game/scene/scene_notices.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "game/scene/auto_framing.hpp"

namespace sks::game {

namespace {

struct Box {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{-std::numeric_limits<float>::max()};
};

Box bounds(const SceneMesh& mesh) {
  Box b;
  for (const glm::vec3& p : mesh.positions) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  }
  return b;
}

// The camera's view and projection at a 16:9 frame where the file gives no aspect ratio.
glm::mat4 view_projection(const Viewpoint& v, float site_size) {
  const float aspect = v.aspect_ratio > 0.0f ? v.aspect_ratio : 16.0f / 9.0f;
  const float far = v.zfar > 0.0f ? v.zfar : std::max(site_size * 10.0f, 1000.0f);
  const glm::mat4 projection = v.orthographic ? glm::ortho(-v.xmag, v.xmag, -v.ymag, v.ymag, v.znear, far)
                                              : glm::perspective(v.yfov, aspect, v.znear, far);
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), v.position) * glm::mat4_cast(v.orientation);
  return projection * glm::inverse(world);
}

// False only when every corner lies beyond one and the same plane of the view.
bool may_see(const glm::mat4& vp, const Box& box) {
  std::array<int, 6> beyond{};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p{(corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y, (corner & 4) ? box.hi.z : box.lo.z};
    const glm::vec4 c = vp * glm::vec4(p, 1.0f);
    for (int axis = 0; axis < 3; ++axis) {
      beyond[static_cast<std::size_t>(2 * axis)] += c[axis] < -c.w ? 1 : 0;
      beyond[static_cast<std::size_t>(2 * axis + 1)] += c[axis] > c.w ? 1 : 0;
    }
  }
  return std::none_of(beyond.begin(), beyond.end(), [](int n) { return n == 8; });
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
  Box site;
  for (const SceneBuilding& b : scene.buildings) boxes.push_back(bounds(b.mesh));
  for (const SceneScenery& s : scene.scenery) boxes.push_back(bounds(s.mesh));
  for (const Box& b : boxes) {
    site.lo = glm::min(site.lo, b.lo);
    site.hi = glm::max(site.hi, b.hi);
  }
  const float size = glm::length(site.hi - site.lo);
  for (const Viewpoint& v : scene.viewpoints) {
    if (v.node == framed_viewpoint_node) continue;  // framed on the site
    const glm::mat4 vp = view_projection(v, size);
    if (std::none_of(boxes.begin(), boxes.end(), [&](const Box& b) { return may_see(vp, b); }))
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

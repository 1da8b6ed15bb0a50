#include "game/presentation/scene/auto_framing.hpp"

#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace sks::game {
namespace {

// A box-shaped building from `lo` to `hi` (its eight corners are all a framing sees).
SceneBuilding box_building(glm::vec3 lo, glm::vec3 hi) {
  SceneBuilding b;
  MeshShape shape;
  for (int c = 0; c < 8; ++c) shape.positions.push_back({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
  b.mesh = place_shape(std::move(shape));
  return b;
}

// The farthest any corner of the scene's meshes lands from the image's centre, in each axis, as
// a fraction of the half-image (1 is the edge), and whether every corner is in front.
struct Framing {
  float x = 0.0f;
  float y = 0.0f;
  bool all_in_front = true;
};

Framing framing_of(const Viewpoint& v, const PresentationScene& scene, float aspect) {
  const glm::mat4 view = glm::inverse(glm::translate(glm::mat4(1.0f), v.position) * glm::mat4_cast(v.orientation));
  const glm::mat4 projection = glm::perspective(v.yfov, aspect, v.znear, 1e5f);
  Framing f;
  for (const SceneBuilding& b : scene.buildings)
    for (const glm::vec3& p : world_positions(b.mesh)) {
      const glm::vec4 clip = projection * view * glm::vec4(p, 1.0f);
      if (!(clip.w > v.znear)) f.all_in_front = false;
      f.x = std::max(f.x, std::abs(clip.x / clip.w));
      f.y = std::max(f.y, std::abs(clip.y / clip.w));
    }
  return f;
}

TEST(AutoFraming, AnOverviewAndEachSideFrameTheBuildings) {
  PresentationScene scene;
  scene.buildings.push_back(box_building({-40, 0, -10}, {-20, 30, 10}));
  scene.buildings.push_back(box_building({25, 0, 30}, {60, 12, 55}));
  const std::vector<Viewpoint> views = framing_viewpoints(scene);
  ASSERT_EQ(views.size(), 5u);
  const char* names[] = {"overview", "front", "right", "back", "left"};
  for (std::uint32_t i = 0; i < views.size(); ++i) {
    const Viewpoint& v = views[i];
    EXPECT_EQ(v.name, names[i]);
    EXPECT_EQ(v.order, i);
    EXPECT_EQ(v.node, framed_viewpoint_node) << "no camera node stands for it";
    EXPECT_FALSE(v.orthographic);
    for (const float aspect : {4.0f / 3.0f, 16.0f / 9.0f}) {
      const Framing f = framing_of(v, scene, aspect);
      EXPECT_TRUE(f.all_in_front) << v.name;
      EXPECT_LE(f.x, 1.0f) << v.name << " at " << aspect << ": every corner in the image";
      EXPECT_LE(f.y, 1.0f) << v.name << " at " << aspect;
    }
    const Framing at_four_thirds = framing_of(v, scene, 4.0f / 3.0f);
    EXPECT_GT(std::max(at_four_thirds.x, at_four_thirds.y), 0.85f) << v.name << ": the site fills the view, a tenth to spare";
    // Upright: the camera's right stays level.
    EXPECT_NEAR((v.orientation * glm::vec3(1, 0, 0)).y, 0.0f, 1e-5f) << v.name;
  }
  EXPECT_GT(views[0].position.y, views[1].position.y) << "the overview looks down from higher up";
  EXPECT_GT(views[1].position.z, 55.0f) << "the front is seen from +z";
  EXPECT_GT(views[2].position.x, 60.0f) << "the right from +x";
  EXPECT_LT(views[3].position.z, -10.0f) << "the back from -z";
  EXPECT_LT(views[4].position.x, -40.0f) << "the left from -x";
}

TEST(AutoFraming, SceneryIsFramedWhereThereAreNoBuildings) {
  PresentationScene scene;
  SceneScenery ground;
  ground.mesh = box_building({-5, 0, -5}, {5, 0, 5}).mesh;
  scene.scenery.push_back(ground);
  const std::vector<Viewpoint> views = framing_viewpoints(scene);
  ASSERT_EQ(views.size(), 5u);
  EXPECT_GT(views[0].position.y, 0.0f);
  EXPECT_TRUE(framing_viewpoints(PresentationScene{}).empty()) << "nothing to frame";
}

TEST(AutoFraming, TheSameSceneGivesTheSameBits) {
  PresentationScene scene;
  scene.buildings.push_back(box_building({1.25f, 0, 3.5f}, {7.75f, 21, 9}));
  const std::vector<Viewpoint> a = framing_viewpoints(scene), b = framing_viewpoints(scene);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].orientation, b[i].orientation);
  }
}

}  // namespace
}  // namespace sks::game

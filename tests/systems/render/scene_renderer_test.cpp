#include "systems/render/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/scene_mesh.hpp"
#include "components/selected.hpp"
#include "components/scenery.hpp"
#include "components/sun.hpp"
#include "engine/core/vertex_normals.hpp"
#include "engine/gfx/image_io.hpp"
#include "engine/platform/headless_context.hpp"
#include "game/presentation/scene/auto_framing.hpp"
#include "game/presentation/scene/presentation_scene.hpp"
#include "game/presentation/scene/scene_setup.hpp"
#include "systems/render/scene_camera.hpp"
#include "engine/core/civil_time.hpp"
#include "systems/sun/solar_position.hpp"
#include "tests/support/test_sites.hpp"

namespace sks::render {
namespace {

using test::box_mesh;
using test::ground_square;
using test::straight_down;

const std::filesystem::path source_dir = SKETCHSTAGE_SOURCE_DIR;

SceneRenderOptions options(bool shadows, std::optional<std::uint32_t> viewpoint) {
  SceneRenderOptions o;
  o.shadows = shadows;
  o.viewpoint = viewpoint;
  return o;
}

int luminance(const std::uint8_t* p) { return (p[0] * 3 + p[1] * 6 + p[2]) / 10; }

int different_pixels(const gfx::Rgba8Image& a, const gfx::Rgba8Image& b, int tolerance = 0) {
  int count = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4)
    for (std::size_t c = 0; c < 3; ++c)
      if (std::abs(a.pixels[i + c] - b.pixels[i + c]) > tolerance) {
        ++count;
        break;
      }
  return count;
}

struct ScreenPoint {
  int x = -1;
  int y = -1;
  bool on_screen = false;
};

ScreenPoint project(const ecs::World& world, glm::vec3 p, int width, int height,
                    std::optional<std::uint32_t> viewpoint = {}) {
  const SceneCamera camera = scene_camera(world, static_cast<float>(width) / static_cast<float>(height), viewpoint);
  const glm::vec4 clip = camera.projection * camera.view * glm::vec4(p, 1.0f);
  if (clip.w <= 0.0f) return {};
  const float x = (clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(width);
  const float y = (0.5f - clip.y / clip.w * 0.5f) * static_cast<float>(height);
  const ScreenPoint s{static_cast<int>(x), static_cast<int>(y), true};
  return {s.x, s.y, s.x >= 0 && s.y >= 0 && s.x < width && s.y < height};
}

class DemoSiteRendering : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new game::PresentationScene(game::load_presentation_scene(demo_site())); }
  static void TearDownTestSuite() {
    delete scene_;
    scene_ = nullptr;
  }
  static std::filesystem::path demo_site() { return source_dir / "assets/scenes/demo_site.gltf"; }

  void SetUp() override {
    game::add_scene_to_world(world_, *scene_);
    world_.set_tick(600);
  }

  gfx::Rgba8Image render(const SceneRenderOptions& options = {}) {
    renderer_.render(world_, width_, height_, options);
    return context_.read_pixels();
  }

  ecs::Entity building(std::size_t i) {
    std::size_t seen = 0;
    ecs::Entity found;
    world_.view<const Building>().each([&](ecs::Entity e, const Building&) {
      if (seen++ == i) found = e;
    });
    return found;
  }

  static game::PresentationScene* scene_;
  const int width_ = 320;
  const int height_ = 180;
  platform::HeadlessContext context_{{320, 180}};
  SceneRenderer renderer_{context_.gl(), 1024};
  ecs::World world_;
};

game::PresentationScene* DemoSiteRendering::scene_ = nullptr;

TEST_F(DemoSiteRendering, ShowsTheSiteUnderTheSky) {
  const gfx::Rgba8Image image = render();
  std::size_t parts = 0;  // one draw per material of each mesh
  for (const game::SceneBuilding& b : scene_->buildings) parts += b.mesh.geometry().parts.size();
  for (const game::SceneScenery& s : scene_->scenery) parts += s.mesh.geometry().parts.size();
  EXPECT_GT(parts, scene_->buildings.size() + scene_->scenery.size());
  EXPECT_EQ(renderer_.last_frame().draws, parts);
  EXPECT_TRUE(renderer_.last_frame().shadow_pass());
  // The sky fills the top rows; the site (not sky-coloured) a row below the horizon.
  const std::uint8_t* sky = image.pixel(width_ / 2, 2);
  EXPECT_GT(sky[2], sky[0]) << "blue sky";
  EXPECT_GT(different_pixels(image, gfx::Rgba8Image{width_, height_, std::vector<std::uint8_t>(image.pixels.size(), 0)}), 0);
  int site = 0;
  for (int x = 0; x < width_; ++x) site += (image.pixel(x, height_ * 4 / 5)[2] != sky[2]) ? 1 : 0;
  EXPECT_GT(site, width_ * 9 / 10);
}

// Each tower's axis at half its height casts its shadow onto the ground down the sun's direction;
// where the overview sees that point, shadows on must darken it.
TEST_F(DemoSiteRendering, TowersCastShadowsOntoTheGround) {
  const std::uint32_t overview = 1;
  const gfx::Rgba8Image lit = render(options(false, overview));
  const gfx::Rgba8Image shadowed = render(options(true, overview));
  EXPECT_GT(different_pixels(lit, shadowed, 8), width_ * height_ / 50);
  const glm::vec3 d = glm::normalize(world_.read_singleton<Sun>()->direction);
  int seen = 0;
  int darkened = 0;
  for (const game::SceneBuilding& b : scene_->buildings) {
    const glm::vec3 lo = b.mesh.lo, hi = b.mesh.hi;
    const glm::vec3 mid{0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), 0.5f * (lo.z + hi.z)};
    const glm::vec3 on_ground = mid - d * ((mid.y - lo.y) / d.y);
    const ScreenPoint s = project(world_, on_ground, width_, height_, overview);
    if (!s.on_screen) continue;
    ++seen;
    if (luminance(shadowed.pixel(s.x, s.y)) < luminance(lit.pixel(s.x, s.y)) * 3 / 4) ++darkened;
  }
  ASSERT_GE(seen, 3);
  EXPECT_GE(darkened * 2, seen) << darkened << " of " << seen << " shadow points are darkened";
}

// A fresh renderer uploads the site's textures while its first lit pass runs, the shadow map
// already bound: that frame's shadows must be the same as a later frame's.
TEST_F(DemoSiteRendering, AFreshRenderersFirstFrameHasItsShadows) {
  const std::uint32_t overview = 1;
  const gfx::Rgba8Image later = [&] {
    render(options(true, overview));
    return render(options(true, overview));
  }();
  SceneRenderer fresh(context_.gl(), 1024);
  fresh.render(world_, width_, height_, options(true, overview));
  EXPECT_EQ(different_pixels(context_.read_pixels(), later, 2), 0);
}

TEST_F(DemoSiteRendering, TurningTheSunMovesTheShadows) {
  const gfx::Rgba8Image before = render();
  world_.singleton<Sun>().direction = glm::normalize(glm::vec3(0.5f, -0.6f, 0.3f));
  const gfx::Rgba8Image after = render();
  EXPECT_TRUE(renderer_.last_frame().shadow_pass()) << "a new sun needs a new shadow map";
  EXPECT_GT(different_pixels(before, after, 8), width_ * height_ / 50);
}

TEST_F(DemoSiteRendering, TheSelectedBuildingAndOnlyItChanges) {
  const gfx::Rgba8Image plain = render();
  world_.emplace<Selected>(building(0), Selected{0});
  const gfx::Rgba8Image selected = render();
  EXPECT_FALSE(renderer_.last_frame().shadow_pass()) << "selecting changes no geometry";
  // Only where the building is: everything outside its projected box is as it was.
  const game::SceneBuilding& b = scene_->buildings[0];
  int min_x = width_, min_y = height_, max_x = -1, max_y = -1;
  for (const glm::vec3& p : world_positions(b.mesh)) {
    const ScreenPoint s = project(world_, p, width_, height_);
    min_x = std::min(min_x, s.x);
    min_y = std::min(min_y, s.y);
    max_x = std::max(max_x, s.x);
    max_y = std::max(max_y, s.y);
  }
  int inside = 0;
  int outside = 0;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::uint8_t* a = plain.pixel(x, y);
      const std::uint8_t* c = selected.pixel(x, y);
      if (a[0] == c[0] && a[1] == c[1] && a[2] == c[2]) continue;
      (x >= min_x - 1 && x <= max_x + 1 && y >= min_y - 1 && y <= max_y + 1 ? inside : outside) += 1;
    }
  EXPECT_GT(inside, 20);
  EXPECT_EQ(outside, 0);
}

TEST_F(DemoSiteRendering, ADeformedBuildingChangesItsSilhouetteAndIsUploadedOncePerRevision) {
  const gfx::Rgba8Image rest = render();
  const std::size_t uploads = renderer_.upload_count();
  const ecs::Entity tower = building(0);
  const SceneMesh& mesh = world_.read<SceneMesh>(tower);
  const float base = mesh.lo.y;
  DeformedMesh deformed{world_positions(mesh), world_normals(mesh), 1};
  for (glm::vec3& p : deformed.positions) p.y = base + (p.y - base) * 1.6f;  // stretched up
  world_.emplace<DeformedMesh>(tower, deformed);
  const gfx::Rgba8Image stretched = render();
  EXPECT_EQ(renderer_.upload_count(), uploads + 1);
  EXPECT_TRUE(renderer_.last_frame().shadow_pass());
  EXPECT_GT(different_pixels(rest, stretched, 8), 50);

  const gfx::Rgba8Image again = render();
  EXPECT_EQ(renderer_.upload_count(), uploads + 1) << "the same revision is not uploaded again";
  EXPECT_FALSE(renderer_.last_frame().shadow_pass()) << "nor is the shadow map rendered again";
  EXPECT_EQ(different_pixels(stretched, again), 0);

  world_.get<DeformedMesh>(tower) = DeformedMesh{world_positions(mesh), world_normals(mesh), 2};
  const gfx::Rgba8Image back = render();
  EXPECT_EQ(renderer_.upload_count(), uploads + 2);
  EXPECT_EQ(different_pixels(rest, back), 0) << "the rest shape again, the rest picture again";
}

TEST_F(DemoSiteRendering, TheSameWorldGivesTheSamePixelsInAFreshRenderer) {
  const gfx::Rgba8Image first = render();
  gfx::Rgba8Image second;
  {
    SceneRenderer fresh(context_.gl(), 1024);
    fresh.render(world_, width_, height_);
    second = context_.read_pixels();
  }
  EXPECT_EQ(first.pixels, second.pixels);
}

TEST_F(DemoSiteRendering, RenderingDoesNotChangeTheWorld) {
  world_.emplace<Selected>(building(2), Selected{590});
  const std::uint64_t before = world_.state_hash(ecs::HashMode::full).combined;
  render();
  renderer_.render_hud_line("mode: present", width_, height_);
  EXPECT_EQ(world_.state_hash(ecs::HashMode::full).combined, before);
}

TEST_F(DemoSiteRendering, AskingForAViewpointTheSceneLacksThrows) {
  EXPECT_THROW(renderer_.render(world_, width_, height_, options(true, 99u)), std::runtime_error);
}

// A site without cameras (the demo site's taken away) is seen from its framed overview: the
// buildings span most of the picture and none is cut off at its edge.
TEST(CameraLessSiteRendering, TheFramedOverviewShowsEveryBuildingLarge) {
  game::PresentationScene site = game::load_presentation_scene(source_dir / "assets/scenes/demo_site.gltf");
  site.viewpoints = game::framing_viewpoints(site);
  game::PresentationScene ground_only = site;
  ground_only.buildings.clear();
  const int width = 320, height = 180;
  platform::HeadlessContext context({width, height});
  const auto render_of = [&](const game::PresentationScene& scene) {
    ecs::World world;
    game::add_scene_to_world(world, scene);
    SceneRenderer renderer(context.gl(), 1024);  // its meshes are the world's entities'
    renderer.render(world, width, height, options(false, 0u));
    return context.read_pixels();
  };
  const gfx::Rgba8Image with = render_of(site), without = render_of(ground_only);
  int lo_x = width, hi_x = -1, lo_y = height, hi_y = -1, covered = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* a = with.pixel(x, y);
      const std::uint8_t* b = without.pixel(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 6) continue;
      ++covered;
      lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
    }
  EXPECT_GT(lo_x, 0);
  EXPECT_LT(hi_x, width - 1);
  EXPECT_GT(lo_y, 0);
  EXPECT_LT(hi_y, height - 1) << "no building cut off at the picture's edge";
  EXPECT_GT(std::max(double(hi_x - lo_x) / width, double(hi_y - lo_y) / height), 0.7) << "the site spans most of the picture";
  EXPECT_GT(covered, width * height / 8) << "the buildings fill a good share of it";
}

// The ground runs on to the horizon under the sky: from every viewpoint of the demo site, from
// its framed views and from high straight above, what lies more than 5 degrees below the horizon
// is ground (green above blue), never sky showing past the edge of the site's ground. The site's
// ground is drawn alone, so that blue water and sky-lit walls do not count.
TEST(SkyAndHorizon, NoSkyShowsBelowTheHorizonFromAnyViewpoint) {
  game::PresentationScene site = game::load_presentation_scene(source_dir / "assets/scenes/demo_site.gltf");
  Viewpoint high_above;  // 3 km up, looking straight down, north up the picture
  high_above.name = "high above";
  high_above.position = {0, 3000, 0};
  high_above.orientation = glm::angleAxis(-0.5f * 3.14159265f, glm::vec3(1, 0, 0));
  std::vector<Viewpoint> views = site.viewpoints;
  for (const Viewpoint& v : game::framing_viewpoints(site)) views.push_back(v);
  views.push_back(high_above);
  for (std::uint32_t i = 0; i < views.size(); ++i) views[i].order = i;
  site.viewpoints = views;
  site.buildings.clear();
  std::erase_if(site.scenery, [](const game::SceneScenery& s) { return s.scenery.name != "ground"; });
  ASSERT_EQ(site.scenery.size(), 1u) << "the demo site has one ground";
  const int width = 192, height = 108;
  platform::HeadlessContext context({width, height});
  ecs::World world;
  game::add_scene_to_world(world, site);
  SceneRenderer renderer(context.gl(), 1024);
  for (std::uint32_t i = 0; i < views.size(); ++i) {
    renderer.render(world, width, height, options(true, i));
    const gfx::Rgba8Image image = context.read_pixels();
    const SceneCamera camera = scene_camera(world, static_cast<float>(width) / static_cast<float>(height), i);
    const glm::mat4 inverse = glm::inverse(camera.projection * camera.view);
    int below = 0, sky_like = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const glm::vec2 ndc{(static_cast<float>(x) + 0.5f) / static_cast<float>(width) * 2.0f - 1.0f,
                            1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(height) * 2.0f};
        const glm::vec4 near = inverse * glm::vec4(ndc, -1.0f, 1.0f), middle = inverse * glm::vec4(ndc, 0.0f, 1.0f);
        const glm::vec3 ray = glm::normalize(glm::vec3(middle) / middle.w - glm::vec3(near) / near.w);
        if (ray.y > -0.0872f) continue;  // sin(5 degrees)
        ++below;
        const std::uint8_t* p = image.pixel(x, y);
        if (p[2] >= p[1]) ++sky_like;  // as blue as green or bluer
      }
    EXPECT_GT(below, 0) << views[i].name;
    EXPECT_EQ(sky_like, 0) << views[i].name << ": " << sky_like << " of " << below << " pixels below the horizon look like sky";
  }
}

// A tower's shadow, seen from straight above, points away from the sun where the solar position
// puts it, and is as long as its height over the tangent of the sun's elevation: Paris on a June
// morning (the sun in the east) and on a December noon (low in the south).
TEST(SunPlacedShadows, PointWhereTheSolarPositionSays) {
  game::PresentationScene site;
  site.scenery.push_back(ground_square(60.0f));
  game::SceneBuilding tower;
  tower.building.name = "tower";
  tower.mesh = box_mesh({-2, 0, -2}, {2, 10, 2});
  site.buildings.push_back(tower);
  site.viewpoints = {straight_down(40.0f)};
  const int size = 320;
  platform::HeadlessContext context({size, size});
  for (const char* when : {"2026-06-21T09:00", "2026-12-21T12:00"}) {
    const sun::SolarPosition position = sun::solar_position(julian_day(parse_civil_time(when), 1.0), {48.85, 2.35});
    site.sun.direction = glm::vec3(sun::sunlight_direction(position, 0.0));
    ecs::World world;
    game::add_scene_to_world(world, site);
    SceneRenderer renderer(context.gl(), 2048);
    renderer.render(world, size, size, options(false, 0u));
    const gfx::Rgba8Image lit = context.read_pixels();
    renderer.render(world, size, size, options(true, 0u));
    const gfx::Rgba8Image shadowed = context.read_pixels();
    // The shadow: ground pixels (outside the tower's own square) that the shadow pass visibly darkened.
    const float metres_per_pixel = 80.0f / static_cast<float>(size);
    glm::dvec2 sum{0.0};
    int count = 0;
    float reach = 0.0f;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const glm::vec2 ground_at = (glm::vec2(static_cast<float>(x), static_cast<float>(y)) + 0.5f) * metres_per_pixel - 40.0f;  // x, z
        if (std::abs(ground_at.x) <= 2.5f && std::abs(ground_at.y) <= 2.5f) continue;
        if (luminance(lit.pixel(x, y)) - luminance(shadowed.pixel(x, y)) < 8) continue;  // a low sun shades little
        sum += glm::dvec2(ground_at);
        ++count;
        reach = std::max(reach, glm::length(ground_at));
      }
    ASSERT_GT(count, 100) << when << ": a shadow on the ground";
    const glm::vec2 away = glm::normalize(glm::vec2(site.sun.direction.x, site.sun.direction.z));
    const glm::vec2 seen = glm::normalize(glm::vec2(sum / static_cast<double>(count)));
    EXPECT_GT(glm::dot(away, seen), std::cos(5.0f * 3.14159265f / 180.0f)) << when << ": within 5 degrees of away from the sun";
    const float length = 10.0f / std::tan(static_cast<float>(position.elevation_deg) * 3.14159265f / 180.0f);
    EXPECT_NEAR(reach, length, 0.15f * length + 3.0f) << when << ": as long as the sun's height makes it";
  }
}

// Under multisampling a building's edge pixels are blends of the building and what is behind
// it: from straight above, a box turned 30 degrees shows its flat top on flat ground, two colours
// only with one sample a pixel, and the pixels its slanted edges cross mixed with four.
TEST(Multisampling, BlendsTheEdgePixelsOfABuilding) {
  game::PresentationScene site;
  site.scenery.push_back(ground_square(60.0f, {0.25f, 0.45f, 0.20f, 1.0f}));
  game::SceneBuilding box;
  MeshShape shape = test::box_shape({-10, 0, -10}, {10, 8, 10});
  paint_whole(shape, plain_material({0.60f, 0.25f, 0.20f, 1.0f}));
  box.mesh = place_shape(std::move(shape), glm::mat4_cast(glm::angleAxis(0.5236f, glm::vec3(0, 1, 0))));
  site.buildings.push_back(box);
  site.viewpoints = {straight_down(25.0f)};
  const auto mixed_pixels = [&](int samples) {
    platform::HeadlessContext context({200, 200, 24, 8, samples});
    ecs::World world;
    game::add_scene_to_world(world, site);
    SceneRenderer renderer(context.gl(), 1024);
    renderer.render(world, 200, 200, options(false, 0u));
    const gfx::Rgba8Image image = context.read_pixels();
    const std::uint8_t* roof = image.pixel(100, 100);
    const std::uint8_t* lawn = image.pixel(5, 5);
    const auto near = [](const std::uint8_t* a, const std::uint8_t* b) {
      return std::abs(a[0] - b[0]) <= 2 && std::abs(a[1] - b[1]) <= 2 && std::abs(a[2] - b[2]) <= 2;
    };
    int mixed = 0;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 200; ++x) mixed += near(image.pixel(x, y), roof) || near(image.pixel(x, y), lawn) ? 0 : 1;
    return std::pair(mixed, context.samples());
  };
  const auto [single, one] = mixed_pixels(1);
  const auto [multi, four] = mixed_pixels(4);
  EXPECT_EQ(one, 1);
  EXPECT_EQ(four, 4);
  EXPECT_EQ(single, 0) << "one sample a pixel: every pixel is roof or lawn";
  // The square's edges are 4 x 20 m at 4 px a metre, 320 px long; the pixels they cross are mixed
  // wherever the edge splits a pixel's samples (on this slant, about two pixels in three).
  EXPECT_GT(multi, 120) << "four samples blend the edges";
}

// A grove of one tree shape placed 25 times is drawn in one instanced draw (and the ground in
// another), and looks as the same trees do when each has geometry of its own.
TEST(Instancing, CopiesOfAShapeLookAsSeparateMeshesDoInOneDraw) {
  const SurfaceMaterial bark = plain_material({0.35f, 0.55f, 0.30f, 1.0f});
  const SharedShape tree(std::make_shared<const MeshShape>([&] {
    MeshShape shape = test::box_shape({-1, 0, -1}, {1, 6, 1});
    paint_whole(shape, bark);
    return shape;
  }()));
  const auto grove = [&](bool shared) {
    game::PresentationScene site;
    site.scenery.push_back(ground_square(40.0f, {0.6f, 0.6f, 0.55f, 1.0f}));
    for (int i = 0; i < 25; ++i) {
      const glm::vec3 at(-24.0f + 12.0f * static_cast<float>(i % 5), 0.0f, -24.0f + 12.0f * static_cast<float>(i / 5));
      game::SceneScenery copy{Scenery{static_cast<std::uint32_t>(i + 1), "tree"}, {}};
      copy.mesh = shared ? place_shape(tree, glm::translate(glm::mat4(1.0f), at))
                         : test::painted(test::box_shape(at + glm::vec3(-1, 0, -1), at + glm::vec3(1, 6, 1)), bark);
      site.scenery.push_back(copy);
    }
    Viewpoint v = straight_down(30.0f);
    v.orientation = glm::angleAxis(-1.1f, glm::vec3(1, 0, 0));  // looking down at a slant, so that the trees' sides show
    v.position = {0, 60, 30};
    site.viewpoints = {v};
    return site;
  };
  const auto render = [&](const game::PresentationScene& site, SceneFrameStats& stats) {
    platform::HeadlessContext context({160, 160});
    ecs::World world;
    game::add_scene_to_world(world, site);
    Sun& sun = world.singleton<Sun>();
    sun.direction = glm::normalize(glm::vec3(0.5f, -1.0f, 0.3f));
    SceneRenderer renderer(context.gl(), 1024);
    renderer.render(world, 160, 160, options(true, 0u));
    stats = renderer.last_frame();
    return context.read_pixels();
  };
  SceneFrameStats shared_stats, separate_stats;
  const gfx::Rgba8Image shared = render(grove(true), shared_stats);
  const gfx::Rgba8Image separate = render(grove(false), separate_stats);
  EXPECT_EQ(shared_stats.draws, 26u);
  EXPECT_EQ(separate_stats.draws, 26u);
  EXPECT_EQ(separate_stats.draw_calls, 26u);
  EXPECT_EQ(shared_stats.draw_calls, 2u) << "the ground, then every tree at once";
  EXPECT_LE(different_pixels(shared, separate, 2), 160 * 160 / 500) << "the same picture, but for rounding";
  game::PresentationScene bare = grove(true);
  bare.scenery.resize(1);
  EXPECT_GT(different_pixels(shared, render(bare, shared_stats), 8), 160 * 160 / 20) << "and the trees are in it";
}

// Golden images (tests/systems/render/golden): small, compared with a tolerance so that another
// llvmpipe build may differ by rounding. SKETCHSTAGE_UPDATE_GOLDEN=1 writes them anew.
class DemoSiteGolden : public DemoSiteRendering, public ::testing::WithParamInterface<std::uint32_t> {};

TEST_P(DemoSiteGolden, MatchesTheReferenceImage) {
  const std::uint32_t viewpoint = GetParam();
  const gfx::Rgba8Image image = render(options(true, viewpoint));
  const std::filesystem::path golden =
      source_dir / "tests/systems/render/golden" / ("demo_site_viewpoint_" + std::to_string(viewpoint) + ".png");
  const char* update = std::getenv("SKETCHSTAGE_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") gfx::write_png(golden, image.width, image.height, image.pixels);
  const gfx::Rgba8Image expected = gfx::read_image_rgba8(golden);
  ASSERT_EQ(expected.width, image.width);
  ASSERT_EQ(expected.height, image.height);
  EXPECT_LE(different_pixels(expected, image, 12), width_ * height_ / 200) << "more than 0.5% of pixels differ";
}

INSTANTIATE_TEST_SUITE_P(TwoViewpoints, DemoSiteGolden, ::testing::Values(0u, 1u));

}  // namespace
}  // namespace sks::render

#include "systems/presentation/id_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "components/building.hpp"
#include "components/deformed_mesh.hpp"
#include "components/presentation_camera.hpp"
#include "components/scene_mesh.hpp"

namespace sks::presentation {

namespace {

struct Projected {
  double x = 0.0, y = 0.0;  // buffer pixels
  double inverse_depth = 0.0;
  bool in_front = false;
};

double edge(const Projected& a, const Projected& b, double px, double py) { return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x); }

// Calls cover(x, y, depth) for every buffer pixel whose centre lies in the triangle. Only
// triangles facing the camera: a building is closed, so its front faces cover all it covers and
// are nearer than its back faces. Triangles reaching behind the near plane are left out: the site
// lies in front of every viewpoint.
template <class Cover>
void rasterise(const Projected& a, const Projected& b, const Projected& c, int width, int height, Cover&& cover) {
  if (!a.in_front || !b.in_front || !c.in_front) return;
  const double area = edge(a, b, c.x, c.y);
  if (!(area < 0.0)) return;  // y runs down the buffer: counter-clockwise in the world is negative here
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
  const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
  const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double ea = edge(b, c, px, py), eb = edge(c, a, px, py), ec = edge(a, b, px, py);
      if (ea > 0.0 || eb > 0.0 || ec > 0.0) continue;  // outside: an edge value of the other sign than the area
      // 1/depth is linear on the screen: interpolate it, not the depth.
      cover(x, y, area / (ea * a.inverse_depth + eb * b.inverse_depth + ec * c.inverse_depth));
    }
}

}  // namespace

IdBuffer::IdBuffer(const ecs::World& world, int scale, bool keep_coverage) : scale_(std::max(1, scale)) {
  const PresentationCamera* camera = world.read_singleton<PresentationCamera>();
  const ecs::Pool<Building>* pool = world.find_pool<Building>();
  if (camera == nullptr || pool == nullptr) return;
  width_ = static_cast<int>(canvas_width) / scale_;
  height_ = static_cast<int>(canvas_height) / scale_;
  ids_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), no_building);
  depth_.assign(ids_.size(), std::numeric_limits<double>::infinity());
  const ScreenProjection projection(*camera);
  std::vector<ecs::Entity> entities(pool->entities().begin(), pool->entities().end());
  std::sort(entities.begin(), entities.end(), [](ecs::Entity a, ecs::Entity b) { return a.index < b.index; });
  // Which building last covered each pixel: counts each building's pixels once, without clearing.
  std::vector<std::uint32_t> stamp(ids_.size(), no_building);
  std::vector<Projected> points;
  std::vector<glm::vec3> rest_positions;
  std::span<const glm::vec3> positions;
  for (const ecs::Entity e : entities) {
    const SceneMesh* mesh = world.find_read<SceneMesh>(e);
    if (mesh == nullptr) continue;
    const DeformedMesh* shown = world.find_read<DeformedMesh>(e);
    const MeshShape& shape = mesh->geometry();
    if (shown == nullptr || shown->positions.size() != shape.positions.size()) {
      rest_positions = world_positions(*mesh);
      positions = rest_positions;
    } else {
      positions = shown->positions;
    }
    points.clear();
    for (const glm::vec3& p : positions) {
      const std::optional<ScreenPoint> s = projection.project(glm::dvec3(p));
      points.push_back(s ? Projected{s->pixel.x / scale_, s->pixel.y / scale_, 1.0 / s->depth, true} : Projected{});
    }
    const std::uint32_t id = static_cast<std::uint32_t>(buildings_.size());
    BuildingRaster raster{e, 0, 0};
    if (keep_coverage) coverage_starts_.push_back(coverage_.size());
    for (std::size_t t = 0; t + 2 < shape.indices.size(); t += 3)
      rasterise(points[shape.indices[t]], points[shape.indices[t + 1]], points[shape.indices[t + 2]], width_, height_,
                [&](int x, int y, double depth) {
                  const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
                  if (stamp[i] != id) {
                    stamp[i] = id;
                    ++raster.covered;
                    if (keep_coverage) coverage_.push_back(static_cast<std::uint32_t>(i));
                  }
                  if (depth < depth_[i]) {
                    depth_[i] = depth;
                    ids_[i] = id;
                  }
                });
    buildings_.push_back(raster);
  }
  for (const std::uint32_t id : ids_)
    if (id != no_building) ++buildings_[id].visible;
}

std::span<const std::uint32_t> IdBuffer::coverage(std::uint32_t index) const {
  if (index >= coverage_starts_.size()) return {};
  const std::size_t end = index + 1 < coverage_starts_.size() ? coverage_starts_[index + 1] : coverage_.size();
  return std::span<const std::uint32_t>(coverage_).subspan(coverage_starts_[index], end - coverage_starts_[index]);
}

std::uint32_t IdBuffer::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return no_building;
  return ids_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
}

std::optional<ecs::Entity> IdBuffer::building_at(const glm::dvec2& canvas_pixel) const {
  const std::uint32_t id = at(static_cast<int>(std::floor(canvas_pixel.x / scale_)), static_cast<int>(std::floor(canvas_pixel.y / scale_)));
  if (id == no_building) return std::nullopt;
  return buildings_[id].entity;
}

}  // namespace sks::presentation

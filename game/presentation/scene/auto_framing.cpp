#include "game/presentation/scene/auto_framing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "engine/core/portable_math.hpp"

namespace sks::game {

namespace {

struct Direction {
  const char* name;
  double azimuth_deg;    // about +y, from +z towards +x
  double elevation_deg;  // above the horizon
};

// The overview looks down from above the front-right corner; the sides from a little above the
// ground, as a visitor standing back would see them.
constexpr std::array<Direction, 5> directions{{
    {"overview", 45.0, 35.0}, {"front", 0.0, 12.0}, {"right", 90.0, 12.0}, {"back", 180.0, 12.0}, {"left", 270.0, 12.0}}};

constexpr float framed_yfov = 0.8f;
constexpr double tan_half_yfov = 0.42279321873816178;  // tan(0.4), worked out once
constexpr double least_aspect = 4.0 / 3.0;              // wider screens only add room at the sides
constexpr double border = 1.1;                          // a tenth to spare around the site

// What a framing must show: the corners of the buildings' boxes, or of the scenery's where there
// are none. Boxes, not vertices: a site of many nodes that share meshes frames in a time and
// memory that grow with its node count, not with its triangles.
std::vector<glm::dvec3> framed_points(const PresentationScene& scene) {
  std::vector<glm::dvec3> points;
  const auto add_corners = [&](const SceneMesh& mesh) {
    if (mesh.empty()) return;
    for (int c = 0; c < 8; ++c)
      points.emplace_back(c & 1 ? mesh.hi.x : mesh.lo.x, c & 2 ? mesh.hi.y : mesh.lo.y, c & 4 ? mesh.hi.z : mesh.lo.z);
  };
  for (const SceneBuilding& b : scene.buildings) add_corners(b.mesh);
  if (points.empty())
    for (const SceneScenery& s : scene.scenery) add_corners(s.mesh);
  return points;
}

// Along one image axis `side` (right or up), the camera offset along it and its least distance
// back along `back` such that every point lies within tan_half of the view's half-width: with
// a_i = x_i + t z_i and b_i = x_i - t z_i, the camera needs c + t d >= max a and c - t d <= min b.
struct AxisFit {
  double offset = 0.0;
  double distance = 0.0;
};

AxisFit fit_axis(const std::vector<glm::dvec3>& points, const glm::dvec3& side, const glm::dvec3& back, double tan_half) {
  double most = std::numeric_limits<double>::lowest(), least = std::numeric_limits<double>::max();
  for (const glm::dvec3& p : points) {
    const double x = glm::dot(p, side), z = glm::dot(p, back);
    most = std::max(most, x + tan_half * z);
    least = std::min(least, x - tan_half * z);
  }
  return {0.5 * (most + least), (most - least) / (2.0 * tan_half)};
}

Viewpoint framed(const std::vector<glm::dvec3>& points, const Direction& d, std::uint32_t order) {
  const double azimuth = d.azimuth_deg * pi / 180.0, elevation = d.elevation_deg * pi / 180.0;
  const glm::dvec3 back{portable_cos(elevation) * portable_sin(azimuth), portable_sin(elevation),
                        portable_cos(elevation) * portable_cos(azimuth)};
  const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0.0, 1.0, 0.0), back));
  const glm::dvec3 up = glm::cross(back, right);
  const AxisFit across = fit_axis(points, right, back, tan_half_yfov * least_aspect / border);
  const AxisFit along = fit_axis(points, up, back, tan_half_yfov / border);
  // The farther of the two fits keeps both; a site with no depth at all (one point) leaves the
  // camera on it, so it stands a metre back.
  const double fitted = std::max(across.distance, along.distance);
  double nearest = std::numeric_limits<double>::max();
  for (const glm::dvec3& p : points) nearest = std::min(nearest, fitted - glm::dot(p, back));
  const double pushed = nearest > 0.1 ? 0.0 : 1.0 - nearest;
  Viewpoint v;
  v.order = order;
  v.node = framed_viewpoint_node;
  v.name = d.name;
  v.position = glm::vec3(across.offset * right + along.offset * up + (fitted + pushed) * back);
  v.orientation = glm::quat(glm::normalize(glm::quat_cast(glm::dmat3(right, up, back))));  // looks down its -z
  v.yfov = framed_yfov;
  // Half way to the nearest point: depth keeps its precision on large sites.
  v.znear = static_cast<float>(std::max(0.05, 0.5 * (nearest + pushed)));
  return v;
}

}  // namespace

std::vector<Viewpoint> framing_viewpoints(const PresentationScene& scene) {
  const std::vector<glm::dvec3> points = framed_points(scene);
  std::vector<Viewpoint> out;
  if (points.empty()) return out;
  for (const Direction& d : directions) out.push_back(framed(points, d, static_cast<std::uint32_t>(out.size())));
  return out;
}

}  // namespace sks::game

#include "tools/demo_site/site_mesh.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "tools/demo_site/site_textures.hpp"

namespace sks::demo_site {

namespace {

constexpr double pi = 3.14159265358979323846;

std::uint16_t index(std::size_t i) { return static_cast<std::uint16_t>(i); }

// How many whole `unit`s fit `length`, at least one.
float whole_units(float length, float unit) {
  const int n = static_cast<int>(length / unit + 0.5f);
  return static_cast<float>(n < 1 ? 1 : n);
}

// A grid of (columns+1) x (rings+1) vertices from `origin` along `across` and `up`, facing
// `normal`; texture coordinates from (0, uv_extent.y) at the origin to (uv_extent.x, 0).
void add_grid(Mesh& m, glm::vec3 origin, glm::vec3 across, glm::vec3 up, glm::vec3 normal, int columns, int rings,
              glm::vec2 uv_extent) {
  const std::size_t base = m.positions.size();
  for (int r = 0; r <= rings; ++r)
    for (int c = 0; c <= columns; ++c) {
      const float u = static_cast<float>(c) / static_cast<float>(columns);
      const float v = static_cast<float>(r) / static_cast<float>(rings);
      m.positions.push_back(origin + across * u + up * v);
      m.normals.push_back(normal);
      m.uvs.push_back({u * uv_extent.x, (1.0f - v) * uv_extent.y});
    }
  const auto row = static_cast<std::size_t>(columns + 1);
  for (int r = 0; r < rings; ++r)
    for (int c = 0; c < columns; ++c) {
      const std::size_t a = base + static_cast<std::size_t>(r) * row + static_cast<std::size_t>(c);
      m.indices.insert(m.indices.end(), {index(a), index(a + 1), index(a + row + 1), index(a), index(a + row + 1), index(a + row)});
    }
}

}  // namespace

void Mesh::append(const Mesh& other, glm::vec3 offset) {
  const std::size_t base = positions.size();
  for (const glm::vec3& p : other.positions) positions.push_back(p + offset);
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  for (std::uint16_t i : other.indices) indices.push_back(index(base + i));
}

double turn_sin(double turns) {
  double x = (turns - std::floor(turns + 0.5)) * 2.0 * pi;  // in [-pi, pi]
  double term = x;
  double sum = x;
  for (int n = 1; n < 14; ++n) {
    term *= -x * x / static_cast<double>((2 * n) * (2 * n + 1));
    sum += term;
  }
  return sum;
}

double turn_cos(double turns) { return turn_sin(turns + 0.25); }

Mesh box_walls(float width, float depth, float height, int rings, int columns) {
  Mesh m;
  const float hw = width / 2;
  const float hd = depth / 2;
  const glm::vec3 up(0, height, 0);
  const float storeys = whole_units(height, storey_height) / facade_bays;
  const glm::vec2 front(whole_units(width, bay_width) / facade_bays, storeys);
  const glm::vec2 side(whole_units(depth, bay_width) / facade_bays, storeys);
  add_grid(m, {-hw, 0, hd}, {width, 0, 0}, up, {0, 0, 1}, columns, rings, front);     // front (+z)
  add_grid(m, {hw, 0, hd}, {0, 0, -depth}, up, {1, 0, 0}, columns, rings, side);      // right (+x)
  add_grid(m, {hw, 0, -hd}, {-width, 0, 0}, up, {0, 0, -1}, columns, rings, front);   // back (-z)
  add_grid(m, {-hw, 0, -hd}, {0, 0, depth}, up, {-1, 0, 0}, columns, rings, side);    // left (-x)
  return m;
}

Mesh box_roof(float width, float depth, float height, int columns) {
  Mesh m;
  add_grid(m, {-width / 2, height, depth / 2}, {width, 0, 0}, {0, 0, -depth}, {0, 1, 0}, columns, columns,
           {width / 4.0f, depth / 4.0f});
  return m;
}

Mesh box_tower(float width, float depth, float height, int rings, int columns) {
  Mesh m = box_walls(width, depth, height, rings, columns);
  m.append(box_roof(width, depth, height, columns), glm::vec3(0));
  return m;
}

Mesh round_walls(float radius, float height, int segments, int rings) {
  Mesh m;
  const float panels = whole_units(2.0f * static_cast<float>(pi) * radius, 1.5f) / 4.0f;
  const float storeys = whole_units(height, storey_height) / 4.0f;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const double t = static_cast<double>(s) / segments;
      const float v = static_cast<float>(r) / static_cast<float>(rings);
      const glm::vec3 n(static_cast<float>(turn_cos(t)), 0.0f, static_cast<float>(-turn_sin(t)));
      m.positions.push_back(n * radius + glm::vec3(0, height * v, 0));
      m.normals.push_back(n);
      m.uvs.push_back({static_cast<float>(t) * panels, (1.0f - v) * storeys});
    }
  const auto row = static_cast<std::size_t>(segments + 1);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const std::size_t a = static_cast<std::size_t>(r) * row + static_cast<std::size_t>(s);
      m.indices.insert(m.indices.end(), {index(a), index(a + 1), index(a + row + 1), index(a), index(a + row + 1), index(a + row)});
    }
  return m;
}

Mesh disc(float rx, float rz, float y, int segments) {
  Mesh m;
  const auto add = [&](glm::vec3 p) {
    m.positions.push_back(p);
    m.normals.push_back({0, 1, 0});
    m.uvs.push_back({p.x / 4.0f, p.z / 4.0f});
  };
  add({0, y, 0});
  for (int s = 0; s < segments; ++s) {
    const double t = static_cast<double>(s) / segments;
    add({rx * static_cast<float>(turn_cos(t)), y, -rz * static_cast<float>(turn_sin(t))});
  }
  for (int s = 0; s < segments; ++s)
    m.indices.insert(m.indices.end(), {0, index(1 + static_cast<std::size_t>(s)), index(1 + static_cast<std::size_t>((s + 1) % segments))});
  return m;
}

Mesh quad(float width, float depth, float y, glm::vec2 uv_extent) {
  Mesh m;
  add_grid(m, {-width / 2, y, depth / 2}, {width, 0, 0}, {0, 0, -depth}, {0, 1, 0}, 1, 1, uv_extent);
  return m;
}

Mesh tree_trunk(float height) { return box_tower(0.35f, 0.35f, height * 0.35f, 1, 1); }

Mesh tree_crown(float height, float crown_radius, int sides) {
  const float trunk = height * 0.35f;
  Mesh m;
  const glm::vec3 apex(0, height, 0);
  for (int s = 0; s < sides; ++s) {
    const double t0 = static_cast<double>(s) / sides;
    const double t1 = static_cast<double>(s + 1) / sides;
    const glm::vec3 a(crown_radius * static_cast<float>(turn_cos(t0)), trunk, -crown_radius * static_cast<float>(turn_sin(t0)));
    const glm::vec3 b(crown_radius * static_cast<float>(turn_cos(t1)), trunk, -crown_radius * static_cast<float>(turn_sin(t1)));
    const glm::vec3 n = glm::normalize(glm::cross(b - a, apex - a));
    const std::size_t base = m.positions.size();
    m.positions.insert(m.positions.end(), {a, b, apex});
    m.normals.insert(m.normals.end(), {n, n, n});
    m.uvs.insert(m.uvs.end(), {{0, 1}, {1, 1}, {0.5f, 0}});
    m.indices.insert(m.indices.end(), {index(base), index(base + 1), index(base + 2)});
  }
  return m;
}

}  // namespace sks::demo_site

#include "tools/demo_site/site_mesh.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace sks::demo_site {

namespace {

constexpr double pi = 3.14159265358979323846;

std::uint16_t index(std::size_t i) { return static_cast<std::uint16_t>(i); }

// A grid of (columns+1) x (rings+1) vertices from `origin` along `across` and `up`, facing `normal`.
void add_grid(Mesh& m, glm::vec3 origin, glm::vec3 across, glm::vec3 up, glm::vec3 normal, int columns, int rings) {
  const std::size_t base = m.positions.size();
  for (int r = 0; r <= rings; ++r)
    for (int c = 0; c <= columns; ++c) {
      m.positions.push_back(origin + across * (static_cast<float>(c) / static_cast<float>(columns)) +
                            up * (static_cast<float>(r) / static_cast<float>(rings)));
      m.normals.push_back(normal);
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

Mesh box_tower(float width, float depth, float height, int rings, int columns) {
  Mesh m;
  const float hw = width / 2;
  const float hd = depth / 2;
  const glm::vec3 up(0, height, 0);
  add_grid(m, {-hw, 0, hd}, {width, 0, 0}, up, {0, 0, 1}, columns, rings);     // front (+z)
  add_grid(m, {hw, 0, hd}, {0, 0, -depth}, up, {1, 0, 0}, columns, rings);     // right (+x)
  add_grid(m, {hw, 0, -hd}, {-width, 0, 0}, up, {0, 0, -1}, columns, rings);   // back (-z)
  add_grid(m, {-hw, 0, -hd}, {0, 0, depth}, up, {-1, 0, 0}, columns, rings);   // left (-x)
  add_grid(m, {-hw, height, hd}, {width, 0, 0}, {0, 0, -depth}, {0, 1, 0}, columns, columns);  // roof
  return m;
}

Mesh round_tower(float radius, float height, int segments, int rings) {
  Mesh m;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const double t = static_cast<double>(s) / segments;
      const glm::vec3 n(static_cast<float>(turn_cos(t)), 0.0f, static_cast<float>(-turn_sin(t)));
      m.positions.push_back(n * radius + glm::vec3(0, height * static_cast<float>(r) / static_cast<float>(rings), 0));
      m.normals.push_back(n);
    }
  const auto row = static_cast<std::size_t>(segments + 1);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const std::size_t a = static_cast<std::size_t>(r) * row + static_cast<std::size_t>(s);
      m.indices.insert(m.indices.end(), {index(a), index(a + 1), index(a + row + 1), index(a), index(a + row + 1), index(a + row)});
    }
  m.append(disc(radius, radius, height, segments), glm::vec3(0));
  return m;
}

Mesh disc(float rx, float rz, float y, int segments) {
  Mesh m;
  m.positions.push_back({0, y, 0});
  m.normals.push_back({0, 1, 0});
  for (int s = 0; s < segments; ++s) {
    const double t = static_cast<double>(s) / segments;
    m.positions.push_back({rx * static_cast<float>(turn_cos(t)), y, -rz * static_cast<float>(turn_sin(t))});
    m.normals.push_back({0, 1, 0});
  }
  for (int s = 0; s < segments; ++s)
    m.indices.insert(m.indices.end(), {0, index(1 + static_cast<std::size_t>(s)), index(1 + static_cast<std::size_t>((s + 1) % segments))});
  return m;
}

Mesh quad(float width, float depth, float y) {
  Mesh m;
  add_grid(m, {-width / 2, y, depth / 2}, {width, 0, 0}, {0, 0, -depth}, {0, 1, 0}, 1, 1);
  return m;
}

Mesh tree(float height, float crown_radius, int sides) {
  const float trunk = height * 0.35f;
  Mesh m = box_tower(0.35f, 0.35f, trunk, 1, 1);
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
    m.indices.insert(m.indices.end(), {index(base), index(base + 1), index(base + 2)});
  }
  return m;
}

}  // namespace sks::demo_site

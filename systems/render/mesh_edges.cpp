#include "systems/render/mesh_edges.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace sks::render {

namespace {

constexpr float crease_cosine = 0.766f;   // cos 40 degrees
constexpr float coplanar_cosine = 0.9999f;

struct PositionKey {
  std::uint32_t x, y, z;
  bool operator==(const PositionKey&) const = default;
};

struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    return (static_cast<std::size_t>(k.x) * 73856093u) ^ (static_cast<std::size_t>(k.y) * 19349663u) ^ (static_cast<std::size_t>(k.z) * 83492791u);
  }
};

PositionKey key_of(glm::vec3 p) {
  PositionKey k;
  std::memcpy(&k.x, &p.x, 4);
  std::memcpy(&k.y, &p.y, 4);
  std::memcpy(&k.z, &p.z, 4);
  return k;
}

}  // namespace

glm::vec3 face_normal(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices, std::uint32_t face) {
  const glm::vec3 a = positions[indices[3 * face]];
  const glm::vec3 b = positions[indices[3 * face + 1]];
  const glm::vec3 c = positions[indices[3 * face + 2]];
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float length = glm::length(n);
  return length > 0.0f ? n / length : glm::vec3(0.0f);
}

std::vector<MeshEdge> mesh_edges(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices) {
  // Welded vertex of every vertex: the first vertex at its exact position.
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> first_at;
  std::vector<std::uint32_t> welded(positions.size());
  for (std::uint32_t i = 0; i < positions.size(); ++i) welded[i] = first_at.emplace(key_of(positions[i]), i).first->second;

  struct Found {
    std::uint32_t a, b, face_a, face_b;
    int faces;
  };
  std::vector<Found> found;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> edge_of;
  const auto faces = static_cast<std::uint32_t>(indices.size() / 3);
  for (std::uint32_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = welded[indices[3 * f + static_cast<std::uint32_t>(k)]];
      const std::uint32_t b = welded[indices[3 * f + static_cast<std::uint32_t>((k + 1) % 3)]];
      if (a == b) continue;  // a degenerate triangle's collapsed side
      const auto key = std::minmax(a, b);
      const auto [it, added] = edge_of.emplace(key, found.size());
      if (added) found.push_back({a, b, f, f, 1});
      else if (found[it->second].faces++ == 1) found[it->second].face_b = f;
    }

  std::vector<MeshEdge> edges;
  for (const Found& e : found) {
    MeshEdge edge{e.a, e.b, e.face_a, e.face_b, EdgeKind::smooth};
    if (e.faces == 1) {
      edge.kind = EdgeKind::boundary;
    } else {
      // Three or more faces on one edge (a non-manifold mesh): drawn as a crease.
      const float cosine = glm::dot(face_normal(positions, indices, e.face_a), face_normal(positions, indices, e.face_b));
      if (e.faces == 2 && cosine > coplanar_cosine) continue;
      edge.kind = e.faces > 2 || cosine < crease_cosine ? EdgeKind::crease : EdgeKind::smooth;
    }
    edges.push_back(edge);
  }
  return edges;
}

}  // namespace sks::render

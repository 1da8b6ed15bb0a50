#include "systems/render/mesh_edges.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/support/test_sites.hpp"

namespace sks::render {
namespace {

int count(const std::vector<MeshEdge>& edges, EdgeKind kind) {
  return static_cast<int>(std::count_if(edges.begin(), edges.end(), [&](const MeshEdge& e) { return e.kind == kind; }));
}

TEST(MeshEdges, AFlatShadedBoxHasItsTwelveCreases) {
  const MeshShape box = test::box_shape({0, 0, 0}, {2, 3, 4});  // a vertex per face corner
  const std::vector<MeshEdge> edges = mesh_edges(box.positions, box.indices);
  EXPECT_EQ(edges.size(), 12u) << "the faces' diagonals lie in their planes and are left out";
  EXPECT_EQ(count(edges, EdgeKind::crease), 12);
  for (const MeshEdge& e : edges) EXPECT_NE(e.face_a, e.face_b);
}

TEST(MeshEdges, AnOpenSquareHasFourBoundaries) {
  const MeshShape square = test::square_shape(5.0f);
  const std::vector<MeshEdge> edges = mesh_edges(square.positions, square.indices);
  EXPECT_EQ(edges.size(), 4u);
  EXPECT_EQ(count(edges, EdgeKind::boundary), 4);
}

TEST(MeshEdges, AFacetedCylinderHasSmoothSidesAndCreasedRims) {
  // Twelve facets, 30 degrees apart: their vertical edges are smooth (silhouette candidates); the
  // rims where the sides meet the caps are creases.
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const float t = 6.2831853f * static_cast<float>(i) / n;
    positions.push_back({std::cos(t), 0, std::sin(t)});
    positions.push_back({std::cos(t), 2, std::sin(t)});
  }
  positions.push_back({0, 0, 0});
  positions.push_back({0, 2, 0});
  const auto bottom = static_cast<std::uint32_t>(2 * n), top = bottom + 1;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * ((i + 1) % n);
    indices.insert(indices.end(), {a, a + 1, b + 1, a, b + 1, b});
    indices.insert(indices.end(), {bottom, a, b, top, b + 1, a + 1});
  }
  const std::vector<MeshEdge> edges = mesh_edges(positions, indices);
  EXPECT_EQ(count(edges, EdgeKind::smooth), n);
  EXPECT_EQ(count(edges, EdgeKind::crease), 2 * n);
  EXPECT_EQ(count(edges, EdgeKind::boundary), 0);
}

TEST(MeshEdges, TheSameMeshGivesTheSameEdges) {
  const MeshShape box = test::box_shape({0, 0, 0}, {2, 3, 4});
  const std::vector<MeshEdge> a = mesh_edges(box.positions, box.indices);
  const std::vector<MeshEdge> b = mesh_edges(box.positions, box.indices);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].a, b[i].a);
    EXPECT_EQ(a[i].b, b[i].b);
  }
}

TEST(MeshEdges, DegenerateTrianglesAddNoEdge) {
  const std::vector<glm::vec3> positions = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  const std::vector<std::uint32_t> indices = {0, 1, 2};
  const std::vector<MeshEdge> edges = mesh_edges(positions, indices);
  EXPECT_EQ(edges.size(), 1u) << "only the side between distinct points";
  EXPECT_EQ(face_normal(positions, indices, 0), glm::vec3(0.0f)) << "no normal, not NaN";
}

}  // namespace
}  // namespace sks::render

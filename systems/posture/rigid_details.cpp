#include "systems/posture/rigid_details.hpp"

#include <glm/geometric.hpp>

namespace sks::posture {

namespace {

// A rotation as a unit complex number (cos, sin).
using Turn = glm::dvec2;

glm::dvec2 unit(glm::dvec2 v) {
  const double l = glm::length(v);
  return l > 0.0 ? v / l : glm::dvec2(1.0, 0.0);
}

Turn turn_between(glm::dvec2 from, glm::dvec2 to) {
  const glm::dvec2 a = unit(from);
  const glm::dvec2 b = unit(to);
  return {glm::dot(a, b), a.x * b.y - a.y * b.x};
}

glm::dvec2 apply(Turn t, glm::dvec2 v) { return {v.x * t.x - v.y * t.y, v.x * t.y + v.y * t.x}; }

// A monotone stand-in for the angle of (x, y), in [0, 4) for [0, 2 pi).
double pseudo_angle(glm::dvec2 d) {
  const double s = std::abs(d.x) + std::abs(d.y);
  if (s <= 0.0) return 0.0;
  const double x = d.x / s;
  const double y = d.y / s;
  if (y >= 0.0) return x >= 0.0 ? y : 1.0 - x;
  return x < 0.0 ? 2.0 - y : 3.0 + x;
}

// The pseudo-angle from `from` to `to`, turning the way a positive angle turns.
double pseudo_angle_between(glm::dvec2 from, glm::dvec2 to) { return pseudo_angle(turn_between(from, to)); }

Turn blend(Turn a, Turn b, double ratio) {
  const glm::dvec2 mixed = (1.0 - ratio) * a + ratio * b;
  const double l = glm::length(mixed);
  return l > 1e-9 ? mixed / l : a;
}

}  // namespace

std::vector<Detail> find_details(const Skeleton& s, std::span<const std::uint32_t> branch) {
  std::vector<int> branch_index(s.nodes.size(), -1);
  for (std::size_t i = 0; i < branch.size(); ++i) branch_index[branch[i]] = static_cast<int>(i);
  std::vector<bool> seen(s.nodes.size(), false);
  for (const std::uint32_t b : branch) seen[b] = true;
  std::vector<Detail> details;
  for (std::size_t i = 0; i + 1 < branch.size(); ++i)
    for (const SkeletonEdge& e : s.edges) {
      const std::uint32_t root = e.a == branch[i] ? e.b : (e.b == branch[i] ? e.a : branch[i]);
      if (root == branch[i] || seen[root]) continue;
      Detail d{static_cast<std::uint32_t>(i), {root}};
      seen[root] = true;
      for (std::size_t k = 0; k < d.nodes.size(); ++k)  // breadth first; the list grows as it goes
        for (const SkeletonEdge& f : s.edges) {
          const std::uint32_t from = d.nodes[k];
          const std::uint32_t next = f.a == from ? f.b : (f.b == from ? f.a : from);
          if (next == from || seen[next]) continue;
          seen[next] = true;
          d.nodes.push_back(next);
        }
      details.push_back(std::move(d));
    }
  return details;
}

glm::dvec2 RigidMove::apply(glm::dvec2 x) const { return to + sks::posture::apply(turn, x - from); }

glm::dvec2 RigidMove::undo(glm::dvec2 x) const {
  return from + sks::posture::apply({turn.x, -turn.y}, x - to);
}

std::vector<RigidMove> detail_moves(const Skeleton& base, std::span<const std::uint32_t> branch,
                                    std::span<const glm::vec2> posed, std::span<const Detail> details) {
  std::vector<RigidMove> moves;
  if (branch.size() < 2 || posed.size() != branch.size()) return moves;
  const auto old_at = [&](std::size_t i) { return glm::dvec2(base.nodes[branch[i]].position); };
  const auto new_at = [&](std::size_t i) { return glm::dvec2(posed[i]); };
  for (const Detail& d : details) {
    const std::size_t i = d.at;
    const Turn towards_tail = turn_between(old_at(i + 1) - old_at(i), new_at(i + 1) - new_at(i));
    Turn turn = towards_tail;
    if (i > 0) {
      const Turn towards_head = turn_between(old_at(i - 1) - old_at(i), new_at(i - 1) - new_at(i));
      const glm::dvec2 next = old_at(i + 1) - old_at(i);
      const double joint = pseudo_angle_between(next, old_at(i - 1) - old_at(i));
      const double ratio = joint > 0.0 ? pseudo_angle_between(next, glm::dvec2(base.nodes[d.nodes[0]].position) - old_at(i)) / joint : 0.0;
      turn = blend(towards_tail, towards_head, ratio);
    }
    moves.push_back({old_at(i), new_at(i), turn});
  }
  return moves;
}

Skeleton pose_skeleton(const Skeleton& base, std::span<const std::uint32_t> branch, std::span<const glm::vec2> posed,
                       std::span<const Detail> details) {
  Skeleton out = base;
  if (branch.size() < 2 || posed.size() != branch.size()) return out;
  for (std::size_t i = 0; i < branch.size(); ++i) out.nodes[branch[i]].position = posed[i];
  const std::vector<RigidMove> moves = detail_moves(base, branch, posed, details);
  for (std::size_t k = 0; k < details.size(); ++k)
    for (const std::uint32_t n : details[k].nodes)
      out.nodes[n].position = glm::vec2(moves[k].apply(glm::dvec2(base.nodes[n].position)));
  return out;
}

}  // namespace sks::posture

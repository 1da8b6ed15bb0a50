#include "systems/posture/beam_chain.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

namespace sks::posture {

namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// A rotation by about `angle` radians: exact for the half-angle tangent angle/2, which differs
// from the angle by under angle^3/12, far below what a tick turns.
glm::dvec2 rotate(glm::dvec2 v, double angle) {
  const double t = 0.5 * angle;
  const double c = (1.0 - t * t) / (1.0 + t * t);
  const double s = 2.0 * t / (1.0 + t * t);
  return {v.x * c - v.y * s, v.x * s + v.y * c};
}

struct Chain {
  std::vector<glm::dvec2> p;
  std::vector<double> w;
  double length = 0.0;
  double mean_width = 0.0;  // along its length
};

std::vector<glm::vec2> solve(const Chain& c, glm::dvec2 force, const BeamSettings& settings) {
  const std::size_t beams = c.p.size() - 1;
  // EI(x) = E w(x)^3 / 12 with E chosen so that a uniform branch of the mean width deflects at
  // its tip by |force| (cantilever: F L^3 / (3 E I)); the caller scales the force by the weight.
  const double mean_i = c.mean_width * c.mean_width * c.mean_width / 12.0;
  const double modulus = c.length * c.length * c.length / (3.0 * mean_i);
  const auto curvature = [&](glm::dvec2 x, double width) {
    return cross(c.p[0] - x, force) / (modulus * width * width * width / 12.0);
  };
  std::vector<double> turn(beams);  // each beam's own bending
  for (std::size_t j = 0; j < beams; ++j) {
    const double length = glm::length(c.p[j] - c.p[j + 1]);
    const glm::dvec2 mid = 0.5 * (c.p[j] + c.p[j + 1]);
    turn[j] = length / 6.0 *
              (curvature(c.p[j + 1], c.w[j + 1]) + 4.0 * curvature(mid, 0.5 * (c.w[j] + c.w[j + 1])) + curvature(c.p[j], c.w[j]));
  }
  std::vector<glm::vec2> out(c.p.size());
  out[beams] = glm::vec2(c.p[beams]);
  glm::dvec2 at = c.p[beams];
  double below = 0.0;  // bending between this beam and the tail
  for (std::size_t k = beams; k-- > 0;) {
    const glm::dvec2 rest = c.p[k] - c.p[k + 1];
    const double length = glm::length(rest);
    const double mean_width = 0.5 * (c.w[k] + c.w[k + 1]);
    const double along = length > 0.0 ? glm::dot(force, rest / length) : 0.0;
    const double strain =
        std::clamp(settings.axial_gain * along / c.length * settings.reference_width / mean_width, -0.5, 1.0);
    // The chord of a bent beam turns by about half its own bending, on top of what lies below it.
    at += rotate(rest, below + 0.5 * turn[k]) * (1.0 + strain);
    below += turn[k];
    out[k] = glm::vec2(at);
  }
  return out;
}

}  // namespace

std::vector<glm::vec2> bend_chain(std::span<const glm::vec2> chain, std::span<const float> weights, glm::vec2 push,
                                  const BeamSettings& settings) {
  if (chain.size() < 2 || weights.size() != chain.size()) return {chain.begin(), chain.end()};
  Chain c;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    c.p.emplace_back(chain[i]);
    c.w.push_back(std::max(1.0, static_cast<double>(weights[i])));
  }
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const double length = glm::length(c.p[i] - c.p[i + 1]);
    c.length += length;
    c.mean_width += length * 0.5 * (c.w[i] + c.w[i + 1]);
  }
  if (c.length <= 0.0) return {chain.begin(), chain.end()};
  c.mean_width /= c.length;
  const glm::dvec2 force = glm::dvec2(push) * std::min(1.0, settings.reference_width / c.mean_width);
  std::vector<glm::vec2> bent = solve(c, force, settings);
  // Never more than the tool: a thin branch would otherwise fly ahead of the pen. Small
  // deformations are linear in the force, so one rescaled solve lands on the tool's distance.
  const double moved = glm::length(glm::dvec2(bent[0]) - c.p[0]);
  const double pushed = glm::length(glm::dvec2(push));
  if (moved > pushed && moved > 0.0) bent = solve(c, force * (pushed / moved), settings);
  return bent;
}

}  // namespace sks::posture

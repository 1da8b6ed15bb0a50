#include "systems/contour/curvature_word.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace sks::contour {

std::vector<double> smoothed_curvature(const ContourLoop& loop, int passes) {
  const std::vector<glm::vec2>& p = loop.points;
  const std::size_t n = p.size();
  std::vector<double> k(n, 0.0);
  if (n < 3) return k;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a(p[(i + n - 1) % n]);
    const glm::dvec2 b(p[i]);
    const glm::dvec2 c(p[(i + 1) % n]);
    const glm::dvec2 ab = b - a;
    const glm::dvec2 bc = c - b;
    const double denominator = glm::length(ab) * glm::length(bc) * glm::length(c - a);
    // Menger curvature: 4 * triangle area / product of its sides; the cross product's sign says
    // which way the loop turns.
    k[i] = denominator > 0.0 ? 2.0 * (ab.x * bc.y - ab.y * bc.x) / denominator : 0.0;
  }
  std::vector<double> tmp(n);
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t i = 0; i < n; ++i) tmp[i] = 0.25 * k[(i + n - 1) % n] + 0.5 * k[i] + 0.25 * k[(i + 1) % n];
    k.swap(tmp);
  }
  return k;
}

std::vector<CurvatureExtremum> curvature_extrema(const std::vector<double>& curvature, double threshold) {
  std::vector<CurvatureExtremum> out;
  const std::size_t n = curvature.size();
  if (n < 3) return out;
  std::size_t start = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (curvature[i] > curvature[start]) start = i;
  out.push_back({start, curvature[start], true});
  bool seeking_minimum = true;
  std::size_t candidate = start;
  for (std::size_t step = 1; step <= n; ++step) {
    const std::size_t i = (start + step) % n;
    const double v = curvature[i];
    const double c = curvature[candidate];
    if (seeking_minimum ? v < c : v > c) {
      candidate = i;
    } else if (seeking_minimum ? v > c + threshold : v < c - threshold) {
      out.push_back({candidate, c, !seeking_minimum});
      seeking_minimum = !seeking_minimum;
      candidate = i;
    }
  }
  // Back at the global maximum: the last confirmed extremum is a minimum, so the word alternates.
  if (!out.back().maximum && out.size() % 2 == 1) out.pop_back();
  return out;
}

std::string curvature_word(const ContourLoop& loop, double threshold) {
  std::string word;
  for (const CurvatureExtremum& e : curvature_extrema(smoothed_curvature(loop), threshold)) {
    if (!word.empty()) word += ' ';
    word += e.maximum ? 'M' : 'm';
    word += e.curvature > 0.0 ? '+' : '-';
  }
  return word;
}

}  // namespace sks::contour

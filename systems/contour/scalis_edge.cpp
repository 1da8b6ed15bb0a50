#include "systems/contour/scalis_edge.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace sks::contour {

namespace {

constexpr std::array<double, 6> gauss6_nodes{-0.9324695142031520, -0.6612093864662645, -0.2386191860831969,
                                             0.2386191860831969,  0.6612093864662645,  0.9324695142031520};
constexpr std::array<double, 6> gauss6_weights{0.1713244923791703, 0.3607615730481386, 0.4679139345726910,
                                               0.4679139345726910, 0.3607615730481386, 0.1713244923791703};
// Four nodes (relative error about 2e-3) are enough where only the side of the iso-line matters.
constexpr std::array<double, 4> gauss4_nodes{-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                             0.8611363115940526};
constexpr std::array<double, 4> gauss4_weights{0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                               0.3478548451374538};
constexpr double max_weight_ratio_per_piece = 1.25;
constexpr double k_squared = kernel_support * kernel_support;
constexpr double min_weight = 1e-3;

// The edge in its own frame, as seen from the query point.
struct LocalFrame {
  glm::dvec2 perpendicular{0.0};  // from the axis to p
  double along = 0.0;             // p's coordinate on the axis
  double distance_squared = 0.0;  // |perpendicular|^2
};

// [t0, t1] where the kernel is non-zero: (t - along)^2 + h^2 <= k^2 s(t)^2, within [0, length].
// Forced inline: g++ otherwise shares one out-of-line copy among the four integrators, and
// calling it took about a third of a full extraction's time (measured at 100 and 1000 edges).
[[gnu::always_inline]] inline bool support_interval(const PreparedEdge& e, const LocalFrame& f, double& t0, double& t1) {
  t0 = 0.0;
  t1 = e.length;
  if (e.support_alpha > 1e-9) {
    const double beta = f.along + e.support_beta_term;
    const double gamma = f.along * f.along + f.distance_squared - e.support_gamma_term;
    const double discriminant = beta * beta - e.support_alpha * gamma;
    if (discriminant <= 0.0) return false;
    const double root = std::sqrt(discriminant);
    t0 = std::max(t0, (beta - root) / e.support_alpha);
    t1 = std::min(t1, (beta + root) / e.support_alpha);
  }
  // A taper steeper than 1/k has no single interval; the integrand's clamp handles it.
  return t1 > t0;
}

template <bool with_gradient, std::size_t N>
void integrate_piece(const PreparedEdge& e, const LocalFrame& f, double ta, double tb, const std::array<double, N>& nodes,
                     const std::array<double, N>& weights, FieldSample& sample) {
  const double middle = 0.5 * (ta + tb);
  const double half = 0.5 * (tb - ta);
  for (std::size_t i = 0; i < N; ++i) {
    const double t = middle + half * nodes[i];
    const double s = e.weight_a + e.slope * t;
    const double v = t - f.along;
    const double q = 1.0 - (f.distance_squared + v * v) / (k_squared * s * s);
    if (q <= 0.0) continue;
    const double w = half * weights[i];
    sample.value += w * q * q * q / s;
    if constexpr (with_gradient) {
      const double pull = w * (-6.0 * q * q / (k_squared * s * s * s));
      sample.gradient += pull * (f.perpendicular - v * e.axis);
    }
  }
}

template <bool with_gradient, bool coarse>
void accumulate(const PreparedEdge& e, glm::dvec2 p, FieldSample& sample) {
  if (e.length == 0.0) return;
  LocalFrame f;
  const glm::dvec2 d = p - e.a;
  f.along = glm::dot(d, e.axis);
  f.perpendicular = d - f.along * e.axis;
  f.distance_squared = glm::dot(f.perpendicular, f.perpendicular);

  double t0 = 0.0;
  double t1 = 0.0;
  if (!support_interval(e, f, t0, t1)) return;

  FieldSample edge_sample;
  // Pieces over which the weight changes by at most 25%, so 6 nodes stay accurate.
  const double s0 = e.weight_a + e.slope * t0;
  const double s1 = e.weight_a + e.slope * t1;
  const double rising = s1 >= s0 ? 1.0 : -1.0;
  double ta = t0;
  double s = s0;
  while (ta < t1) {
    const double next_s = rising > 0.0 ? s * max_weight_ratio_per_piece : s / max_weight_ratio_per_piece;
    const bool last = e.slope == 0.0 || (rising > 0.0 ? next_s >= s1 : next_s <= s1);
    const double tb = last ? t1 : (next_s - e.weight_a) / e.slope;
    if constexpr (coarse) {
      integrate_piece<with_gradient>(e, f, ta, tb, gauss4_nodes, gauss4_weights, edge_sample);
    } else {
      integrate_piece<with_gradient>(e, f, ta, tb, gauss6_nodes, gauss6_weights, edge_sample);
    }
    ta = tb;
    s = next_s;
    if (last) break;
  }
  sample.value += field_normalisation * edge_sample.value;
  if constexpr (with_gradient) sample.gradient += field_normalisation * edge_sample.gradient;
}

}  // namespace

AxisBox support_box(const EdgeGeometry& edge) {
  const double reach = kernel_support * std::max(edge.weight_a, edge.weight_b);
  return {glm::min(edge.a, edge.b) - reach, glm::max(edge.a, edge.b) + reach};
}

PreparedEdge::PreparedEdge(const EdgeGeometry& edge) {
  const glm::dvec2 ab = edge.b - edge.a;
  const double ab_length = std::sqrt(glm::dot(ab, ab));
  if (ab_length < 1e-9) return;
  a = edge.a;
  length = ab_length;
  axis = ab / ab_length;
  weight_a = std::max(edge.weight_a, min_weight);
  const double weight_b = std::max(edge.weight_b, min_weight);
  slope = (weight_b - weight_a) / ab_length;
  support_alpha = 1.0 - k_squared * slope * slope;
  support_beta_term = k_squared * weight_a * slope;
  support_gamma_term = k_squared * weight_a * weight_a;
}

void accumulate_edge(const PreparedEdge& edge, glm::dvec2 p, FieldSample& sample) {
  accumulate<true, false>(edge, p, sample);
}

void accumulate_edge(const EdgeGeometry& edge, glm::dvec2 p, FieldSample& sample) {
  accumulate<true, false>(PreparedEdge(edge), p, sample);
}

double edge_value(const PreparedEdge& edge, glm::dvec2 p) {
  FieldSample sample;
  accumulate<false, false>(edge, p, sample);
  return sample.value;
}

double edge_value(const EdgeGeometry& edge, glm::dvec2 p) { return edge_value(PreparedEdge(edge), p); }

double coarse_edge_value(const PreparedEdge& edge, glm::dvec2 p) {
  FieldSample sample;
  accumulate<false, true>(edge, p, sample);
  return sample.value;
}

}  // namespace sks::contour

#include "systems/presentation/screen_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace sks::presentation {
namespace {

PresentationCamera looking_down_minus_z() {
  PresentationCamera c;
  c.position = {0, 10, 0};
  c.orientation = glm::quat(1, 0, 0, 0);
  c.yfov = 0.8f;
  c.znear = 0.5f;
  return c;
}

TEST(ScreenProjection, TheViewAxisHitsTheCentreAndTheFieldOfViewTheEdges) {
  const ScreenProjection p(looking_down_minus_z());
  const ScreenPoint centre = *p.project({0, 10, -50});
  EXPECT_NEAR(centre.pixel.x, 640.0, 1e-9);
  EXPECT_NEAR(centre.pixel.y, 360.0, 1e-9);
  EXPECT_NEAR(centre.depth, 50.0, 1e-9);
  const double half_height = 50.0 * std::tan(0.5 * static_cast<double>(0.8f));
  EXPECT_NEAR(p.project({0, 10 + half_height, -50})->pixel.y, 0.0, 1e-6) << "y goes down the canvas";
  EXPECT_NEAR(p.project({half_height, 10, -50})->pixel.x, 640.0 + 360.0, 1e-6) << "square pixels";
  EXPECT_FALSE(p.project({0, 10, 10}).has_value()) << "behind the camera";
}

TEST(ScreenProjection, ARayThroughAPixelProjectsBackOntoIt) {
  PresentationCamera c = looking_down_minus_z();
  c.orientation = glm::quat(glm::angleAxis(0.7, glm::normalize(glm::dvec3(0.3, 1, 0.2))));
  const ScreenProjection p(c);
  for (const glm::dvec2 pixel : {glm::dvec2{100, 50}, glm::dvec2{640, 360}, glm::dvec2{1200, 700}}) {
    const glm::dvec3 point = p.ray_origin(pixel) + p.ray_direction(pixel) * 80.0;
    const ScreenPoint back = *p.project(point);
    EXPECT_NEAR(back.pixel.x, pixel.x, 1e-6);
    EXPECT_NEAR(back.pixel.y, pixel.y, 1e-6);
  }
  EXPECT_NEAR(glm::dot(p.right(), p.forward()), 0.0, 1e-6);
}

}  // namespace
}  // namespace sks::presentation

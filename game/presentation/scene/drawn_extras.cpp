#include "game/presentation/scene/drawn_extras.hpp"

#include <stdexcept>

#include "game/presentation/scene/building_settings.hpp"
#include "systems/building/raised_mesh.hpp"
#include "systems/studio/contour_document.hpp"

namespace sks::game {

namespace {

using nlohmann::ordered_json;

ordered_json drawn_block(const DrawnShape& shape) {
  ordered_json drawn;
  drawn["kind"] = shape.profile ? "profile" : "footprint";
  drawn["metres_per_pixel"] = shape.metres_per_pixel;
  if (shape.height) drawn["height"] = *shape.height;
  drawn["origin_pixel"] = {shape.origin_pixel.x, shape.origin_pixel.y};
  drawn["document"] = ordered_json::parse(contour::document_to_json({shape.skeleton, {}}));
  return drawn;
}

}  // namespace

std::string drawn_building_extras(const DrawnShape& shape, std::uint8_t importance, const BuildingDeformation& deformation) {
  ordered_json ours;
  ours["role"] = "building";
  ours["importance"] = importance;
  ours["drawn"] = drawn_block(shape);
  ordered_json extras;
  extras["sketchstage"] = std::move(ours);
  if (deformation != BuildingDeformation{})
    extras["sketchstage"] = ordered_json::parse(building_settings_json(extras.dump(), importance, deformation));
  return extras.dump();
}

std::string with_drawn_shape(const std::string& extras_json, const DrawnShape& shape) {
  ordered_json extras = parse_extras(extras_json);
  if (!extras.is_object()) extras = ordered_json::object();
  if (!extras.contains("sketchstage") || !extras["sketchstage"].is_object()) extras["sketchstage"] = ordered_json::object();
  extras["sketchstage"]["drawn"] = drawn_block(shape);
  return extras.dump();
}

DrawnShape read_drawn_shape(const ExtrasReader& r, const ordered_json& drawn, const std::string& at) {
  DrawnShape out;
  const ordered_json& kind = r.member(drawn, at, "kind");
  if (kind == "profile") out.profile = true;
  else if (kind != "footprint") r.fail(at + "/kind", "must be \"footprint\" or \"profile\"");
  out.metres_per_pixel = r.number_in(r.member(drawn, at, "metres_per_pixel"), at + "/metres_per_pixel", 1e-6, 1e6);
  if (!(out.metres_per_pixel > 0.0)) r.fail(at + "/metres_per_pixel", "must be above 0");
  if (!out.profile) out.height = r.number_in(r.member(drawn, at, "height"), at + "/height", 1e-3, 1e5);
  if (const auto origin = drawn.find("origin_pixel"); origin != drawn.end()) {
    const ordered_json& xy = r.array(*origin, at + "/origin_pixel", 2, 2);
    out.origin_pixel = glm::dvec2(r.number(xy[0], at + "/origin_pixel/0"), r.number(xy[1], at + "/origin_pixel/1"));
  }
  const ordered_json& document = r.member(drawn, at, "document");
  if (!document.is_object()) r.fail(at + "/document", "expected an object (a contour document)");
  try {
    out.skeleton = contour::parse_document_skeleton(document.dump(), "document");
  } catch (const std::exception& e) {
    r.fail(at + "/document", e.what());
  }
  // Written before origin_pixel was: a footprint's mesh stands on its centroid, a profile's on its
  // axis' foot. Only then is the contour extracted: a scene opens without extracting its shapes.
  if (drawn.find("origin_pixel") == drawn.end()) {
    const Contour shape = contour::with_contour(out.skeleton).contour;
    try {
      out.origin_pixel = out.profile ? building::revolve_profile(shape, out.metres_per_pixel).centre_pixels
                                     : building::footprint_centroid(shape);
    } catch (const std::invalid_argument& e) {
      r.fail(at + "/document", e.what());
    }
  }
  return out;
}

}  // namespace sks::game

#include "game/presentation/scene/drawn_extras.hpp"

#include <nlohmann/json.hpp>

#include "game/presentation/scene/building_settings.hpp"
#include "systems/studio/contour_document.hpp"

namespace sks::game {

std::string drawn_building_extras(const DrawnShape& shape, std::uint8_t importance, const BuildingDeformation& deformation) {
  nlohmann::ordered_json drawn;
  drawn["kind"] = shape.profile ? "profile" : "footprint";
  drawn["metres_per_pixel"] = shape.metres_per_pixel;
  if (shape.height) drawn["height"] = *shape.height;
  drawn["document"] = nlohmann::ordered_json::parse(contour::document_to_json({shape.skeleton, {}}));
  nlohmann::ordered_json ours;
  ours["role"] = "building";
  ours["importance"] = importance;
  ours["drawn"] = std::move(drawn);
  nlohmann::ordered_json extras;
  extras["sketchstage"] = std::move(ours);
  if (deformation != BuildingDeformation{})
    extras["sketchstage"] = nlohmann::ordered_json::parse(building_settings_json(extras.dump(), importance, deformation));
  return extras.dump();
}

}  // namespace sks::game

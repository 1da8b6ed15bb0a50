#include "game/presentation/scene/building_settings.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "game/presentation/scene/extras_reader.hpp"

namespace sks::game {

namespace {

using nlohmann::ordered_json;
constexpr const char* key = "sketchstage";
constexpr std::size_t max_bumps = max_deformation_bumps;

BuildingDeformation read_deformation(const ExtrasReader& r, const ordered_json& d, const std::string& at) {
  BuildingDeformation out;
  out.stretch = r.optional_number_in(d, at, "stretch", 0.1, 10.0, 1.0);
  out.bend_angle_deg = r.optional_number_in(d, at, "bend_angle_deg", -180.0, 180.0, 0.0);
  out.bend_direction_deg = r.optional_number_in(d, at, "bend_direction_deg", -360.0, 360.0, 0.0);
  out.twist_deg = r.optional_number_in(d, at, "twist_deg", -720.0, 720.0, 0.0);
  const auto bumps = d.find("bumps");
  if (bumps == d.end()) return out;
  const std::string bp = at + "/bumps";
  if (!bumps->is_array()) r.fail(bp, "expected an array");
  if (bumps->size() > max_bumps) r.fail(bp, "more than " + std::to_string(max_bumps) + " bumps");
  for (std::size_t i = 0; i < bumps->size(); ++i) {
    const std::string p = bp + "/" + std::to_string(i);
    const ordered_json& b = (*bumps)[i];
    if (!b.is_object()) r.fail(p, "expected an object");
    for (const char* required : {"height", "extent", "amount"})
      if (!b.contains(required)) r.fail(p + "/" + required, "missing");
    DeformationBump bump;
    bump.height = r.optional_number_in(b, p, "height", 0.0, 1.0, 0.0);
    bump.extent = r.optional_number_in(b, p, "extent", 0.0, 1.0, 0.0);
    bump.amount = r.optional_number_in(b, p, "amount", -0.9, 4.0, 0.0);
    out.bumps.push_back(bump);
  }
  return out;
}

}  // namespace

BuildingSettings read_building_settings(const std::string& extras_json, const std::string& node_pointer,
                                        const std::string& file) {
  BuildingSettings out;
  const ordered_json extras = parse_extras(extras_json);
  if (!extras.is_object()) return out;  // glTF allows any extras; only an object can hold ours
  const ExtrasReader r(file);
  const std::string at = node_pointer + "/extras";
  const ordered_json* s = r.optional_object(extras, at, key);
  if (s == nullptr) return out;
  out.present = true;
  const std::string sp = at + "/" + key;
  if (const auto role = s->find("role"); role != s->end()) {
    if (*role == "building") out.role = NodeRole::building;
    else if (*role == "scenery") out.role = NodeRole::scenery;
    else r.fail(sp + "/role", "must be \"building\" or \"scenery\"");
  }
  const double importance = r.optional_number_in(*s, sp, "importance", 1.0, 10.0, 5.0);
  if (importance != std::floor(importance)) r.fail(sp + "/importance", "must be a whole number 1 to 10");
  out.importance = static_cast<std::uint8_t>(importance);
  if (const ordered_json* d = r.optional_object(*s, sp, "deformation")) out.deformation = read_deformation(r, *d, sp + "/deformation");
  if (const ordered_json* d = r.optional_object(*s, sp, "drawn")) out.drawn = read_drawn_shape(r, *d, sp + "/drawn");
  return out;
}

std::string building_settings_json(const std::string& old_extras_json, std::uint8_t importance,
                                   const BuildingDeformation& deformation) {
  const ordered_json extras = parse_extras(old_extras_json);
  ordered_json s = ordered_json::object();
  if (extras.is_object() && extras.contains(key) && extras[key].is_object()) s = extras[key];
  s["importance"] = importance;
  ordered_json d = s.contains("deformation") && s["deformation"].is_object() ? s["deformation"] : ordered_json::object();
  d["stretch"] = deformation.stretch;
  d["bend_angle_deg"] = deformation.bend_angle_deg;
  d["bend_direction_deg"] = deformation.bend_direction_deg;
  d["twist_deg"] = deformation.twist_deg;
  d["bumps"] = ordered_json::array();
  for (const DeformationBump& b : deformation.bumps)
    d["bumps"].push_back(ordered_json{{"height", b.height}, {"extent", b.extent}, {"amount", b.amount}});
  s["deformation"] = d;
  return s.dump();
}

}  // namespace sks::game

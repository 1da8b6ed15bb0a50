#include "game/scene/extras_reader.hpp"

#include <cmath>
#include <cstdio>

#include "engine/gltf/gltf_error.hpp"

namespace sks::game {

namespace {

std::string text(double v) {
  char out[32];
  std::snprintf(out, sizeof out, "%g", v);
  return out;
}

}  // namespace

void ExtrasReader::fail(const std::string& pointer, const std::string& what) const { gltf::fail(file_, pointer, what); }

double ExtrasReader::number(const nlohmann::ordered_json& object, const std::string& at, const char* name, double lo, double hi,
                            double fallback) const {
  const auto it = object.find(name);
  if (it == object.end()) return fallback;
  const std::string p = at + "/" + name;
  if (!it->is_number()) fail(p, "expected a number");
  const double v = it->get<double>();
  if (!(std::isfinite(v) && v >= lo && v <= hi)) fail(p, "value " + it->dump() + " is outside " + text(lo) + " to " + text(hi));
  return v;
}

const nlohmann::ordered_json* ExtrasReader::object(const nlohmann::ordered_json& parent, const std::string& at, const char* name) const {
  const auto it = parent.find(name);
  if (it == parent.end()) return nullptr;
  if (!it->is_object()) fail(at + "/" + name, "expected an object");
  return &*it;
}

nlohmann::ordered_json parse_extras(const std::string& extras_json) {
  return extras_json.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json::parse(extras_json);
}

}  // namespace sks::game

#include "engine/gltf/data_checks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/gltf/accessor_reader.hpp"
#include "engine/gltf/gltf_error.hpp"
#include "engine/gltf/json_access.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;
using namespace json_access;

struct Context {
  const json& root;
  const tinygltf::Model& model;
  const std::string& file;
  std::vector<std::string>& warnings;

  void warn(const std::string& pointer, const std::string& what) { warnings.push_back(file + ": " + pointer + ": " + what); }

  // The accessor's values, or nothing where they cannot be had (no data; a layout fault, which
  // file_checks.hpp reports) or say nothing (no buffer view: zeros that stand for data to come,
  // from an extension or a morph target, which the validator does not check either).
  // One accessor at a time: a large file's data is not held twice.
  std::optional<AccessorValues> values(const json* reference) const {
    const std::optional<std::size_t> i = index(reference);
    if (!i || *i >= model.accessors.size()) return std::nullopt;
    if (model.accessors[*i].bufferView < 0 && !model.accessors[*i].sparse.isSparse) return std::nullopt;
    try {
      return read_values(model, static_cast<int>(*i), file);
    } catch (const GltfError&) {
      return std::nullopt;
    }
  }
};

// Float32 rounding of what an exporter wrote.
bool differs(double declared, double actual) { return std::abs(declared - actual) > 1e-6 * std::max(1.0, std::abs(actual)); }

void check_bounds(Context& c, std::size_t accessor, const tinygltf::Accessor& a) {
  if (a.minValues.empty() && a.maxValues.empty()) return;  // nothing declared to compare
  const json index_json = accessor;
  const std::optional<AccessorValues> values = c.values(&index_json);
  if (!values || values->count() == 0) return;
  const std::string ap = "/accessors/" + std::to_string(accessor);
  for (const char* side : {"min", "max"}) {
    const std::vector<double>& declared = std::string(side) == "min" ? a.minValues : a.maxValues;
    if (declared.empty()) continue;
    if (declared.size() != values->components) {
      c.warn(ap + "/" + side, "has " + std::to_string(declared.size()) + " numbers for elements of " + std::to_string(values->components));
      continue;
    }
    for (std::size_t k = 0; k < values->components; ++k) {
      double actual = values->at(0, k);
      for (std::size_t e = 1; e < values->count(); ++e)
        actual = std::string(side) == "min" ? std::min(actual, values->at(e, k)) : std::max(actual, values->at(e, k));
      if (differs(declared[k], actual))
        c.warn(ap + "/" + side + "/" + std::to_string(k), "declares " + std::to_string(declared[k]) + ", the data's " +
                                                              (std::string(side) == "min" ? "least" : "greatest") + " is " + std::to_string(actual));
    }
  }
}

double length3(const AccessorValues& v, std::size_t e) {
  return std::sqrt(v.at(e, 0) * v.at(e, 0) + v.at(e, 1) * v.at(e, 1) + v.at(e, 2) * v.at(e, 2));
}

// The first element for which `bad` holds, if any.
template <class Bad>
std::optional<std::size_t> first_bad(const AccessorValues& v, Bad bad) {
  for (std::size_t e = 0; e < v.count(); ++e)
    if (bad(e)) return e;
  return std::nullopt;
}

void check_attributes(Context& c, const json& attributes, const std::string& pp) {
  std::vector<AccessorValues> weights;
  for (const auto& [name, reference] : attributes.items()) {
    const std::optional<AccessorValues> v = c.values(&reference);
    if (!v) continue;
    const std::string at = pp + "/attributes/" + escaped(name);
    if (name.rfind("COLOR_", 0) == 0) {
      if (const auto e = first_bad(*v, [&](std::size_t i) {
            for (std::size_t k = 0; k < v->components; ++k)
              if (v->at(i, k) < 0.0 || v->at(i, k) > 1.0) return true;
            return false;
          }))
        c.warn(at, "colour " + std::to_string(*e) + " lies outside 0 to 1");
    } else if ((name == "NORMAL" || name == "TANGENT") && v->components >= 3) {
      if (const auto e = first_bad(*v, [&](std::size_t i) { return std::abs(length3(*v, i) - 1.0) > 5e-4; }))
        c.warn(at, "vector " + std::to_string(*e) + " is not of unit length");
      if (name == "TANGENT" && v->components == 4)
        if (const auto e = first_bad(*v, [&](std::size_t i) { return std::abs(std::abs(v->at(i, 3)) - 1.0) > 1e-6; }))
          c.warn(at, "tangent " + std::to_string(*e) + " has w other than 1 or -1");
    } else if (name.rfind("WEIGHTS_", 0) == 0) {
      if (const auto e = first_bad(*v, [&](std::size_t i) {
            for (std::size_t k = 0; k < v->components; ++k)
              if (v->at(i, k) < 0.0) return true;
            return false;
          }))
        c.warn(at, "weight " + std::to_string(*e) + " is negative");
      weights.push_back(*v);
    }
  }
  if (weights.empty()) return;
  for (std::size_t e = 0; e < weights[0].count(); ++e) {
    double sum = 0.0;
    for (const AccessorValues& w : weights)
      for (std::size_t k = 0; e < w.count() && k < w.components; ++k) sum += w.at(e, k);
    if (std::abs(sum - 1.0) > 2e-3) {
      c.warn(pp + "/attributes/WEIGHTS_0", "the weights of vertex " + std::to_string(e) + " sum to " + std::to_string(sum) + ", not 1");
      return;
    }
  }
}

void check_meshes(Context& c) {
  const json* meshes = member(c.root, "meshes");
  if (meshes == nullptr || !meshes->is_array()) return;
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    const json* primitives = member((*meshes)[m], "primitives");
    if (primitives == nullptr || !primitives->is_array()) continue;
    for (std::size_t p = 0; p < primitives->size(); ++p)
      if (const json* attributes = member((*primitives)[p], "attributes"); attributes != nullptr && attributes->is_object())
        check_attributes(c, *attributes, "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p));
  }
}

void check_animations(Context& c) {
  const json* animations = member(c.root, "animations");
  if (animations == nullptr || !animations->is_array()) return;
  for (std::size_t a = 0; a < animations->size(); ++a) {
    const std::string ap = "/animations/" + std::to_string(a);
    const json* samplers = member((*animations)[a], "samplers");
    if (samplers == nullptr || !samplers->is_array()) continue;
    for (std::size_t s = 0; s < samplers->size(); ++s) {
      const std::optional<AccessorValues> times = c.values(member((*samplers)[s], "input"));
      if (!times || times->components != 1) continue;
      if (const auto e = first_bad(*times, [&](std::size_t i) { return times->at(i, 0) < 0.0 || (i > 0 && times->at(i, 0) <= times->at(i - 1, 0)); }))
        c.warn(ap + "/samplers/" + std::to_string(s) + "/input", "key time " + std::to_string(*e) + " is negative or not after the one before");
    }
    const json* channels = member((*animations)[a], "channels");
    if (channels == nullptr || !channels->is_array()) continue;
    for (std::size_t ch = 0; ch < channels->size(); ++ch) {
      const json& channel = (*channels)[ch];
      const json* target = member(channel, "target");
      const auto s = index(channel, "sampler");
      if (target == nullptr || text(*target, "path") != "rotation" || !s || *s >= samplers->size()) continue;
      const std::optional<AccessorValues> q = c.values(member((*samplers)[*s], "output"));
      if (!q || q->components != 4) continue;
      const bool cubic = text((*samplers)[*s], "interpolation") == "CUBICSPLINE";
      if (const auto e = first_bad(*q, [&](std::size_t i) {
            if (cubic && i % 3 != 1) return false;  // tangents need not be unit
            const double n = std::sqrt(q->at(i, 0) * q->at(i, 0) + q->at(i, 1) * q->at(i, 1) + q->at(i, 2) * q->at(i, 2) + q->at(i, 3) * q->at(i, 3));
            return std::abs(n - 1.0) > 5e-4;
          }))
        c.warn(ap + "/channels/" + std::to_string(ch) + "/sampler", "rotation " + std::to_string(*e) + " is not a unit quaternion");
    }
  }
}

void check_skins(Context& c) {
  const json* skins = member(c.root, "skins");
  if (skins == nullptr || !skins->is_array()) return;
  for (std::size_t s = 0; s < skins->size(); ++s) {
    const std::optional<AccessorValues> m = c.values(member((*skins)[s], "inverseBindMatrices"));
    if (!m || m->components != 16) continue;
    // Column-major: the last row is elements 3, 7, 11 and 15.
    if (const auto e = first_bad(*m, [&](std::size_t i) {
          return m->at(i, 3) != 0.0 || m->at(i, 7) != 0.0 || m->at(i, 11) != 0.0 || m->at(i, 15) != 1.0;
        }))
      c.warn("/skins/" + std::to_string(s) + "/inverseBindMatrices", "matrix " + std::to_string(*e) + " is not affine (its last row is not 0 0 0 1)");
  }
}

}  // namespace

void warn_of_data_faults(const json& root, const tinygltf::Model& model, const std::string& file, std::vector<std::string>& warnings) {
  Context c{root, model, file, warnings};
  for (std::size_t a = 0; a < model.accessors.size(); ++a) check_bounds(c, a, model.accessors[a]);
  check_meshes(c);
  check_animations(c);
  check_skins(c);
}

}  // namespace sks::gltf

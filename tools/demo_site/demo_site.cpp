#include "tools/demo_site/demo_site.hpp"

#include <cstring>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "engine/core/prng.hpp"
#include "game/presentation/scene/building_settings.hpp"
#include "tools/demo_site/site_mesh.hpp"
#include "tools/demo_site/site_textures.hpp"

namespace sks::demo_site {

namespace {

using ordered = nlohmann::ordered_json;
constexpr int rings = 24;  // bands up each building's height: enough for a smooth bend and twist

struct Primitive {
  const Mesh* mesh;
  int material;
};

struct Writer {
  ordered root;
  std::vector<std::uint8_t> bin;

  // `target` 0: none (an image's bytes).
  int view(const void* data, std::size_t bytes, int target) {
    const std::size_t offset = bin.size();
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, data, bytes);
    bin.resize((bin.size() + 3) / 4 * 4, 0);  // keep every view 4-byte aligned
    ordered entry = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target != 0) entry["target"] = target;
    root["bufferViews"].push_back(entry);
    return static_cast<int>(root["bufferViews"].size()) - 1;
  }

  int accessor(int view_index, int component, std::size_t count, const char* type) {
    root["accessors"].push_back({{"bufferView", view_index}, {"componentType", component}, {"count", count}, {"type", type}});
    return static_cast<int>(root["accessors"].size()) - 1;
  }

  // A texture of the generated image, repeating, trilinear.
  int texture(const PaletteImage& image) {
    const std::vector<std::uint8_t> png = encode_palette_png(image);
    root["images"].push_back({{"bufferView", view(png.data(), png.size(), 0)}, {"mimeType", "image/png"}});
    if (!root.contains("samplers")) root["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}};
    root["textures"].push_back({{"sampler", 0}, {"source", root["images"].size() - 1}});
    return static_cast<int>(root["textures"].size()) - 1;
  }

  ordered& add_material(const char* name, float r, float g, float b, float a = 1.0f) {
    root["materials"].push_back({{"name", name}, {"pbrMetallicRoughness", {{"baseColorFactor", {r, g, b, a}}, {"metallicFactor", 0.0f}, {"roughnessFactor", 0.9f}}}});
    return root["materials"].back();
  }

  int material(const char* name, float r, float g, float b) {
    add_material(name, r, g, b);
    return static_cast<int>(root["materials"].size()) - 1;
  }

  // White times `texture`, with `lights` (an emissive texture, or -1) glowing at `glow`.
  int textured_material(const char* name, int texture_index, int lights = -1, float glow = 0.0f) {
    ordered& m = add_material(name, 1.0f, 1.0f, 1.0f);
    m["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", texture_index}};
    if (lights >= 0) {
      m["emissiveTexture"] = {{"index", lights}};
      m["emissiveFactor"] = {glow, glow, glow};
    }
    return static_cast<int>(root["materials"].size()) - 1;
  }

  int mesh(const char* name, std::initializer_list<Primitive> primitives) {
    ordered list = ordered::array();
    for (const Primitive& p : primitives) {
      const Mesh& m = *p.mesh;
      glm::vec3 lo = m.positions.front();
      glm::vec3 hi = lo;
      for (const glm::vec3& q : m.positions) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
      const int positions = accessor(view(m.positions.data(), m.positions.size() * 12, 34962), 5126, m.positions.size(), "VEC3");
      root["accessors"][static_cast<std::size_t>(positions)]["min"] = {lo.x, lo.y, lo.z};
      root["accessors"][static_cast<std::size_t>(positions)]["max"] = {hi.x, hi.y, hi.z};
      const int normals = accessor(view(m.normals.data(), m.normals.size() * 12, 34962), 5126, m.normals.size(), "VEC3");
      const int uvs = accessor(view(m.uvs.data(), m.uvs.size() * 8, 34962), 5126, m.uvs.size(), "VEC2");
      const int indices = accessor(view(m.indices.data(), m.indices.size() * 2, 34963), 5123, m.indices.size(), "SCALAR");
      list.push_back({{"attributes", {{"POSITION", positions}, {"NORMAL", normals}, {"TEXCOORD_0", uvs}}}, {"indices", indices}, {"material", p.material}});
    }
    root["meshes"].push_back({{"name", name}, {"primitives", list}});
    return static_cast<int>(root["meshes"].size()) - 1;
  }

  ordered& node(const std::string& name, glm::vec3 at) {
    root["nodes"].push_back({{"name", name}, {"translation", {at.x, at.y, at.z}}});
    root["scenes"][0]["nodes"].push_back(root["nodes"].size() - 1);
    return root["nodes"].back();
  }
};

// The rotation that turns a glTF camera or light (looking down -z, +y up) to look along `forward`.
ordered look_rotation(glm::dvec3 forward, glm::dvec3 up) {
  const glm::dvec3 z = -glm::normalize(forward);
  const glm::dvec3 x = glm::normalize(glm::cross(up, z));
  const glm::dvec3 y = glm::cross(z, x);
  const glm::dquat q = glm::normalize(glm::quat_cast(glm::dmat3(x, y, z)));
  return {q.x, q.y, q.z, q.w};
}

ordered yaw_rotation(double degrees) {
  const double half_turns = degrees / 720.0;
  return {0.0, turn_sin(half_turns), 0.0, turn_cos(half_turns)};
}

struct Tower {
  float x, z, width, depth, height, yaw_deg;
  int importance;
};

// The thesis' top view (fig. 5.5): a crescent of tall towers behind, lower ones at the sides and
// the two nearest the entrance, round towers in the garden.
constexpr Tower condominiums[13] = {
    {-95, -60, 18, 14, 62, 0, 3}, {-65, -62, 18, 14, 70, 0, 4}, {-35, -64, 18, 14, 78, 0, 6}, {-5, -66, 18, 14, 84, 0, 8},
    {25, -64, 18, 14, 78, 0, 5},  {55, -62, 18, 14, 70, 0, 4},  {85, -60, 18, 14, 62, 0, 3},  {-100, -20, 14, 18, 54, 15, 2},
    {-102, 15, 14, 18, 48, 15, 2}, {100, -20, 14, 18, 54, -15, 7}, {102, 15, 14, 18, 48, -15, 5}, {-60, 55, 16, 16, 40, 0, 1},
    {60, 55, 16, 16, 40, 0, 2}};

struct Round {
  float x, z, radius, height;
  int importance;
};
constexpr Round round_towers[3] = {{-20, 20, 7, 90, 10}, {50, 15, 5, 45, 6}, {-60, 0, 5, 40, 4}};

// Footprints trees keep clear of (x, z, half width, half depth), with a margin.
struct Keep {
  float x, z, hx, hz;
};

bool clear_of(const std::vector<Keep>& keep, float x, float z) {
  for (const Keep& k : keep)
    if (x > k.x - k.hx - 3 && x < k.x + k.hx + 3 && z > k.z - k.hz - 3 && z < k.z + k.hz + 3) return false;
  return true;
}

// Makes material `index` see-through (BLEND) with `alpha`.
void make_see_through(Writer& w, int index, float alpha) {
  ordered& m = w.root["materials"][static_cast<std::size_t>(index)];
  m["pbrMetallicRoughness"]["baseColorFactor"][3] = alpha;
  m["alphaMode"] = "BLEND";
}

void add_extras(ordered& node, int importance) {
  node["extras"]["sketchstage"] = ordered::parse(game::building_settings_json("", static_cast<std::uint8_t>(importance), BuildingDeformation{}));
}

}  // namespace

DemoSiteFiles make_demo_site(const std::string& bin_name) {
  Writer w;
  w.root["asset"] = {{"version", "2.0"}, {"generator", "sketchstage tools/demo_site"}};
  w.root["extensionsUsed"] = {"KHR_lights_punctual"};
  w.root["scene"] = 0;
  w.root["scenes"] = {{{"name", "demo site"}, {"nodes", ordered::array()}}};
  std::vector<Keep> keep;

  // Facades with windows that light up at night, glass curtain walls, flat roofs.
  // One statement each: the order in which a call's arguments run differs between compilers.
  const int facade_image = w.texture(facade_texture());
  const int lights_image = w.texture(facade_lights_texture());
  const int facade = w.textured_material("facade", facade_image, lights_image, 0.12f);
  const int curtain_wall = w.textured_material("curtain wall", w.texture(curtain_wall_texture()));
  const int roof = w.material("roof", 0.30f, 0.30f, 0.32f);
  for (int i = 0; i < 13; ++i) {
    const Tower& t = condominiums[i];
    const std::string name = "condominium_" + std::to_string(i + 1);
    const Mesh walls = box_walls(t.width, t.depth, t.height, rings, 3);
    const Mesh top = box_roof(t.width, t.depth, t.height, 3);
    const int mesh = w.mesh(name.c_str(), {{&walls, facade}, {&top, roof}});
    ordered& node = w.node(name, {t.x, 0, t.z});
    node["mesh"] = mesh;
    if (t.yaw_deg != 0) node["rotation"] = yaw_rotation(t.yaw_deg);
    add_extras(node, t.importance);
    keep.push_back({t.x, t.z, 11, 11});
  }
  for (int i = 0; i < 3; ++i) {
    const Round& r = round_towers[i];
    const std::string name = "round_tower_" + std::to_string(i + 1);
    ordered& node = w.node(name, {r.x, 0, r.z});
    const Mesh walls = round_walls(r.radius, r.height, 24, rings);
    const Mesh top = disc(r.radius, r.radius, r.height, 24);
    node["mesh"] = w.mesh(name.c_str(), {{&walls, curtain_wall}, {&top, roof}});
    add_extras(node, r.importance);
    keep.push_back({r.x, r.z, r.radius, r.radius});
  }

  // Scenery: named by the scenery rule (docs/scene-format.md), without sketchstage extras.
  // Wide enough that no viewpoint sees past its edge (the entrance looks down to 40 m ahead).
  const Mesh ground = quad(420, 440, 0, {70, 440.0f / 6.0f});  // the lawn texture is 6 m across
  w.node("ground", {0, 0, 20})["mesh"] = w.mesh("ground", {{&ground, w.textured_material("lawn", w.texture(lawn_texture()))}});
  const Mesh garden = quad(60, 30, 0.02f);
  w.node("garden", {0, 0, 10})["mesh"] = w.mesh("garden", {{&garden, w.material("flower beds", 0.45f, 0.62f, 0.32f)}});
  const Mesh pond = disc(18, 12, 0.05f, 32);
  w.node("pond", {-25, 0, -20})["mesh"] = w.mesh("pond", {{&pond, w.material("water", 0.18f, 0.36f, 0.62f)}});
  keep.push_back({-25, -20, 18, 12});
  // A tiled basin, its water a see-through sheet just under the rim.
  const Mesh basin = box_tower(25, 12, 0.4f, 1, 1);
  const Mesh water = quad(24.6f, 11.6f, 0.42f);
  const int tiles = w.textured_material("pool tiles", w.texture(pool_tiles_texture()));
  const int pool_water = w.material("pool water", 0.10f, 0.42f, 0.58f);
  make_see_through(w, pool_water, 0.55f);
  w.node("swimming_pool", {35, 0, -25})["mesh"] = w.mesh("swimming_pool", {{&basin, tiles}, {&water, pool_water}});
  keep.push_back({35, -25, 12.5f, 6});
  const int clay = w.textured_material("court", w.texture(court_texture()));
  const Mesh court = quad(24, 11, 0.03f);
  for (int i = 0; i < 2; ++i) {
    const std::string name = "tennis_court_" + std::to_string(i + 1);
    const float z = i == 0 ? 48.0f : 62.0f;
    w.node(name, {0, 0, z})["mesh"] = w.mesh(name.c_str(), {{&court, clay}});
    keep.push_back({0, z, 12, 5.5f});
  }
  Mesh playground;
  for (int i = 0; i < 5; ++i)
    playground.append(box_tower(2.0f + static_cast<float>(i % 2), 2.0f, 1.0f + static_cast<float>(i) * 0.6f, 1, 1),
                      {static_cast<float>(i % 3) * 4.5f - 4.5f, 0, static_cast<float>(i / 3) * 5.0f - 2.5f});
  w.node("playground", {-85, 0, 45})["mesh"] = w.mesh("playground", {{&playground, w.material("play", 0.88f, 0.62f, 0.20f)}});
  keep.push_back({-85, 45, 8, 6});

  // The garden's trees, merged into one mesh of two parts (bark, leaves): two draws for all of them.
  Mesh trunks;
  Mesh crowns;
  Prng prng(20060001);
  for (int placed = 0, tries = 0; placed < 90 && tries < 5000; ++tries) {
    const float x = prng.next_unit_float() * 230.0f - 115.0f;
    const float z = prng.next_unit_float() * 170.0f - 85.0f;
    if (!clear_of(keep, x, z)) continue;
    // Drawn one statement each: the order of a call's arguments differs between compilers.
    const float height = 6.0f + prng.next_unit_float() * 5.0f;
    const float crown = 1.8f + prng.next_unit_float() * 1.2f;
    trunks.append(tree_trunk(height), {x, 0, z});
    crowns.append(tree_crown(height, crown, 8), {x, 0, z});
    keep.push_back({x, z, 1, 1});
    ++placed;
  }
  w.node("garden_trees", {0, 0, 0})["mesh"] =
      w.mesh("garden_trees", {{&trunks, w.material("bark", 0.30f, 0.20f, 0.12f)}, {&crowns, w.material("leaves", 0.18f, 0.42f, 0.20f)}});

  // Viewpoints, in walkthrough order (fig. 5.4 and 5.5 and two more).
  struct View {
    const char* name;
    glm::dvec3 eye, target, up;
  };
  const View views[4] = {{"entrance", {0, 14, 150}, {0, 25, -30}, {0, 1, 0}},
                         {"overview", {160, 120, 150}, {0, 10, 0}, {0, 1, 0}},
                         {"top", {0, 300, 0}, {0, 0, 0}, {0, 0, -1}},
                         {"pond_side", {-125, 20, -20}, {10, 30, -20}, {0, 1, 0}}};
  for (const View& v : views) {
    w.root["cameras"].push_back({{"name", v.name}, {"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.5}, {"zfar", 2000.0}}}});
    ordered& node = w.node(v.name, glm::vec3(v.eye));
    node["camera"] = w.root["cameras"].size() - 1;
    node["rotation"] = look_rotation(v.target - v.eye, v.up);
  }

  // The sun: afternoon, from the south-west, 50 degrees up.
  w.root["extensions"]["KHR_lights_punctual"]["lights"] = {{{"name", "sun"}, {"type", "directional"}, {"color", {1.0, 0.96, 0.9}}, {"intensity", 3.0}}};
  ordered& sun = w.node("sun", {0, 200, 0});
  sun["rotation"] = look_rotation({0.45, -0.77, -0.45}, {0, 1, 0});
  sun["extensions"]["KHR_lights_punctual"]["light"] = 0;

  w.root["buffers"] = {{{"uri", bin_name}, {"byteLength", w.bin.size()}}};
  return DemoSiteFiles{w.root.dump(1) + "\n", std::move(w.bin)};
}

}  // namespace sks::demo_site

#include "engine/gltf/model_reader.hpp"

#include <limits>

#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

using nlohmann::json;

const json* member(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// Every array member read, with its pointer, in order.
template <class Read>
void each(const json& root, const char* array, Read read) {
  const json* items = member(root, array);
  if (items == nullptr) return;
  for (std::size_t i = 0; i < items->size(); ++i) read((*items)[i], std::string("/") + array + "/" + std::to_string(i));
}

// Names are for messages only: one of another type is taken as none.
std::string text(const json& object, const char* key) {
  const json* v = member(object, key);
  return v != nullptr && v->is_string() ? v->get<std::string>() : std::string();
}

// json_shape.hpp has checked whole numbers; tinygltf keeps some of them as int.
int small(const json& object, const char* key, int absent, const std::string& pointer, const std::string& file) {
  const json* v = member(object, key);
  if (v == nullptr) return absent;
  const double d = v->get<double>();
  if (d > std::numeric_limits<int>::max() || d < std::numeric_limits<int>::min())
    fail(file, pointer + "/" + key, "too large a number");
  return static_cast<int>(d);
}

std::size_t size(const json& object, const char* key, std::size_t absent) {
  const json* v = member(object, key);
  return v != nullptr ? static_cast<std::size_t>(v->get<double>()) : absent;
}

double number(const json& object, const char* key, double absent) {
  const json* v = member(object, key);
  return v != nullptr ? v->get<double>() : absent;
}

std::vector<double> numbers(const json& object, const char* key) {
  std::vector<double> out;
  if (const json* v = member(object, key))
    for (const json& n : *v) out.push_back(n.get<double>());
  return out;
}

std::vector<int> indices(const json& object, const char* key) {
  std::vector<int> out;
  if (const json* v = member(object, key))
    for (const json& n : *v) out.push_back(static_cast<int>(n.get<double>()));
  return out;
}

std::map<std::string, int> index_map(const json& object) {
  std::map<std::string, int> out;
  for (const auto& [key, value] : object.items()) out[key] = static_cast<int>(value.get<double>());
  return out;
}

// An unknown type is kept as -1, for whatever reads the accessor to refuse.
int accessor_type(const std::string& type) {
  static const std::pair<const char*, int> types[] = {
      {"SCALAR", TINYGLTF_TYPE_SCALAR}, {"VEC2", TINYGLTF_TYPE_VEC2}, {"VEC3", TINYGLTF_TYPE_VEC3}, {"VEC4", TINYGLTF_TYPE_VEC4},
      {"MAT2", TINYGLTF_TYPE_MAT2},     {"MAT3", TINYGLTF_TYPE_MAT3}, {"MAT4", TINYGLTF_TYPE_MAT4}};
  for (const auto& [name, value] : types)
    if (type == name) return value;
  return -1;
}

tinygltf::Accessor read_accessor(const json& a, const std::string& at, const std::string& file) {
  tinygltf::Accessor out;
  out.name = text(a, "name");
  out.bufferView = small(a, "bufferView", -1, at, file);
  out.byteOffset = size(a, "byteOffset", 0);
  out.componentType = small(a, "componentType", -1, at, file);
  out.normalized = a.value("normalized", false);
  out.count = size(a, "count", 0);
  out.type = accessor_type(text(a, "type"));
  out.minValues = numbers(a, "min");
  out.maxValues = numbers(a, "max");
  if (const json* sparse = member(a, "sparse")) {
    const std::string sp = at + "/sparse";
    out.sparse.isSparse = true;
    out.sparse.count = small(*sparse, "count", 0, sp, file);
    const json& i = (*sparse)["indices"];
    out.sparse.indices.bufferView = small(i, "bufferView", -1, sp + "/indices", file);
    out.sparse.indices.byteOffset = small(i, "byteOffset", 0, sp + "/indices", file);
    out.sparse.indices.componentType = small(i, "componentType", -1, sp + "/indices", file);
    const json& v = (*sparse)["values"];
    out.sparse.values.bufferView = small(v, "bufferView", -1, sp + "/values", file);
    out.sparse.values.byteOffset = small(v, "byteOffset", 0, sp + "/values", file);
  }
  return out;
}

tinygltf::Mesh read_mesh(const json& m, const std::string& at, const std::string& file) {
  tinygltf::Mesh out;
  out.name = text(m, "name");
  out.weights = numbers(m, "weights");
  each(m, "primitives", [&](const json& p, const std::string& pp) {
    tinygltf::Primitive prim;
    prim.attributes = index_map(p["attributes"]);
    prim.indices = small(p, "indices", -1, at + pp, file);
    prim.material = small(p, "material", -1, at + pp, file);
    prim.mode = small(p, "mode", TINYGLTF_MODE_TRIANGLES, at + pp, file);
    if (const json* targets = member(p, "targets"))
      for (const json& target : *targets) prim.targets.push_back(index_map(target));
    out.primitives.push_back(std::move(prim));
  });
  return out;
}

tinygltf::Node read_node(const json& n, const std::string& at, const std::string& file) {
  tinygltf::Node out;
  out.name = text(n, "name");
  out.camera = small(n, "camera", -1, at, file);
  out.mesh = small(n, "mesh", -1, at, file);
  out.skin = small(n, "skin", -1, at, file);
  out.children = indices(n, "children");
  out.matrix = numbers(n, "matrix");
  out.rotation = numbers(n, "rotation");
  out.scale = numbers(n, "scale");
  out.translation = numbers(n, "translation");
  out.weights = numbers(n, "weights");
  return out;
}

tinygltf::Camera read_camera(const json& c) {
  tinygltf::Camera out;
  out.name = text(c, "name");
  out.type = text(c, "type");
  if (const json* p = member(c, "perspective")) {
    out.perspective.yfov = number(*p, "yfov", 0.0);
    out.perspective.znear = number(*p, "znear", 0.0);
    out.perspective.zfar = number(*p, "zfar", 0.0);
    out.perspective.aspectRatio = number(*p, "aspectRatio", 0.0);
  }
  if (const json* o = member(c, "orthographic")) {
    out.orthographic.xmag = number(*o, "xmag", 0.0);
    out.orthographic.ymag = number(*o, "ymag", 0.0);
    out.orthographic.znear = number(*o, "znear", 0.0);
    out.orthographic.zfar = number(*o, "zfar", 0.0);
  }
  return out;
}

}  // namespace

tinygltf::Model read_model(const json& root, const std::string& file) {
  tinygltf::Model model;
  model.defaultScene = small(root, "scene", -1, "", file);
  each(root, "buffers", [&](const json& b, const std::string&) {
    tinygltf::Buffer buffer;
    buffer.name = text(b, "name");
    buffer.uri = text(b, "uri");
    model.buffers.push_back(std::move(buffer));
  });
  each(root, "bufferViews", [&](const json& v, const std::string& at) {
    tinygltf::BufferView view;
    view.name = text(v, "name");
    view.buffer = small(v, "buffer", -1, at, file);
    view.byteOffset = size(v, "byteOffset", 0);
    view.byteLength = size(v, "byteLength", 0);
    view.byteStride = size(v, "byteStride", 0);
    view.target = small(v, "target", 0, at, file);
    model.bufferViews.push_back(std::move(view));
  });
  each(root, "accessors", [&](const json& a, const std::string& at) { model.accessors.push_back(read_accessor(a, at, file)); });
  each(root, "meshes", [&](const json& m, const std::string& at) { model.meshes.push_back(read_mesh(m, at, file)); });
  each(root, "nodes", [&](const json& n, const std::string& at) { model.nodes.push_back(read_node(n, at, file)); });
  each(root, "scenes", [&](const json& s, const std::string&) {
    tinygltf::Scene scene;
    scene.name = text(s, "name");
    scene.nodes = indices(s, "nodes");
    model.scenes.push_back(std::move(scene));
  });
  each(root, "cameras", [&](const json& c, const std::string&) { model.cameras.push_back(read_camera(c)); });
  each(root, "materials", [&](const json& m, const std::string&) {
    tinygltf::Material material;
    material.name = text(m, "name");
    model.materials.push_back(std::move(material));
  });
  each(root, "textures", [&](const json& t, const std::string& at) {
    tinygltf::Texture texture;
    texture.name = text(t, "name");
    texture.sampler = small(t, "sampler", -1, at, file);
    texture.source = small(t, "source", -1, at, file);
    model.textures.push_back(std::move(texture));
  });
  each(root, "samplers", [&](const json& s, const std::string& at) {
    tinygltf::Sampler sampler;
    sampler.name = text(s, "name");
    sampler.minFilter = small(s, "minFilter", -1, at, file);
    sampler.magFilter = small(s, "magFilter", -1, at, file);
    sampler.wrapS = small(s, "wrapS", TINYGLTF_TEXTURE_WRAP_REPEAT, at, file);
    sampler.wrapT = small(s, "wrapT", TINYGLTF_TEXTURE_WRAP_REPEAT, at, file);
    model.samplers.push_back(std::move(sampler));
  });
  each(root, "images", [&](const json& i, const std::string& at) {
    tinygltf::Image image;
    image.name = text(i, "name");
    image.uri = text(i, "uri");
    image.mimeType = text(i, "mimeType");
    image.bufferView = small(i, "bufferView", -1, at, file);
    model.images.push_back(std::move(image));
  });
  return model;
}

}  // namespace sks::gltf

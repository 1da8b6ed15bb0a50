#include "engine/gltf/accessor_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

std::string accessor_pointer(int i) { return "/accessors/" + std::to_string(i); }
std::string view_pointer(int i) { return "/bufferViews/" + std::to_string(i); }

std::size_t component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// A checked run of elements inside one buffer view.
struct Run {
  const std::uint8_t* first = nullptr;
  std::size_t stride = 0;
};

// `count` elements of `element` bytes at `offset` into buffer view `view`, `stride` apart (0:
// packed, or the view's stride where `strided`). `owner` is the pointer of what reads them.
Run checked_run(const tinygltf::Model& model, int view, std::size_t offset, std::size_t count, std::size_t element,
                std::size_t alignment, bool strided, const std::string& owner, const std::string& file) {
  if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size())
    fail(file, owner + "/bufferView", "bufferView " + std::to_string(view) + " does not exist");
  const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(view)];
  const std::string vp = view_pointer(view);
  if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model.buffers.size())
    fail(file, vp + "/buffer", "buffer " + std::to_string(v.buffer) + " does not exist");
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(v.buffer)].data;
  if (data.empty()) fail(file, vp, "buffer " + std::to_string(v.buffer) + " has no data (missing or empty)");
  if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
    fail(file, vp + "/byteLength", "byteOffset + byteLength exceeds buffer " + std::to_string(v.buffer) + " (" +
                       std::to_string(v.byteOffset) + " + " + std::to_string(v.byteLength) + " > " + std::to_string(data.size()) + ")");
  std::size_t step = element;
  if (strided && v.byteStride != 0) {
    if (v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4 != 0)
      fail(file, vp + "/byteStride", std::to_string(v.byteStride) + " is not a multiple of 4 from 4 to 252");
    if (v.byteStride < element)
      fail(file, vp + "/byteStride", std::to_string(v.byteStride) + " is smaller than " + owner + "'s element of " +
                                         std::to_string(element) + " bytes");
    step = v.byteStride;
  } else if (!strided && v.byteStride != 0) {
    fail(file, vp + "/byteStride", "must be absent for " + owner + " (indices and sparse data are packed)");
  }
  if ((v.byteOffset + offset) % alignment != 0)
    fail(file, owner, "data at byte " + std::to_string(v.byteOffset + offset) + " of the buffer is not aligned to " +
                          std::to_string(alignment) + " bytes");
  // count is at most the view's length here, so stride*(count-1) cannot overflow.
  if (count > v.byteLength || offset > v.byteLength ||
      step * (count - 1) + element > v.byteLength - offset)
    fail(file, owner, "byteOffset + stride*(count-1) + element size exceeds bufferView " + std::to_string(view) + " (" +
                          std::to_string(offset) + " + " + std::to_string(step) + "*" + std::to_string(count - 1) + " + " +
                          std::to_string(element) + " > " + std::to_string(v.byteLength) + ")");
  return Run{data.data() + v.byteOffset + offset, step};
}

std::uint32_t read_index(const std::uint8_t* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

bool is_index_type(int t) {
  return t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

const tinygltf::Accessor& find_accessor(const tinygltf::Model& model, int accessor, const std::string& user,
                                        const std::string& file) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size())
    fail(file, user, "accessor " + std::to_string(accessor) + " does not exist");
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
  if (a.count == 0) fail(file, accessor_pointer(accessor) + "/count", "must be at least 1");
  return a;
}

}  // namespace

bool lies_in_unloaded_buffer(const tinygltf::Model& model, const tinygltf::Accessor& a) {
  return in_unloaded_buffer(model, a.bufferView) ||
         (a.sparse.isSparse && (in_unloaded_buffer(model, a.sparse.indices.bufferView) || in_unloaded_buffer(model, a.sparse.values.bufferView)));
}

bool in_unloaded_buffer(const tinygltf::Model& model, int view) {
  if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size()) return false;
  const int buffer = model.bufferViews[static_cast<std::size_t>(view)].buffer;
  return buffer >= 0 && static_cast<std::size_t>(buffer) < model.buffers.size() && model.buffers[static_cast<std::size_t>(buffer)].data.empty();
}

void check_buffer_view(const tinygltf::Model& model, int view, const std::string& file) {
  const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(view)];
  if (v.byteLength == 0) fail(file, view_pointer(view) + "/byteLength", "must be at least 1");
  // Indices are read packed; a stride on an index view is a fault in the file.
  checked_run(model, view, 0, 1, 1, 1, v.target != TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, "/bufferViews/" + std::to_string(view), file);
}

namespace {

// Replaces elements by the sparse substitutions; `write(i, bytes)` stores element i.
template <class Write>
void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int accessor, std::size_t element,
                  std::size_t alignment, const std::string& file, Write write) {
  if (!a.sparse.isSparse) return;
  const std::string sp = accessor_pointer(accessor) + "/sparse";
  if (a.sparse.count <= 0 || static_cast<std::size_t>(a.sparse.count) > a.count)
    fail(file, sp + "/count", std::to_string(a.sparse.count) + " is not between 1 and the accessor's count " + std::to_string(a.count));
  const auto count = static_cast<std::size_t>(a.sparse.count);
  const int index_type = a.sparse.indices.componentType;
  if (!is_index_type(index_type)) fail(file, sp + "/indices/componentType", "must be an unsigned integer type");
  if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) fail(file, sp, "negative byteOffset");
  const std::size_t index_size = component_size(index_type);
  const Run indices = checked_run(model, a.sparse.indices.bufferView, static_cast<std::size_t>(a.sparse.indices.byteOffset),
                                  count, index_size, index_size, false, sp + "/indices", file);
  const Run values = checked_run(model, a.sparse.values.bufferView, static_cast<std::size_t>(a.sparse.values.byteOffset),
                                 count, element, alignment, false, sp + "/values", file);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t target = read_index(indices.first + i * index_size, index_type);
    if (target >= a.count)
      fail(file, sp + "/indices", "index " + std::to_string(target) + " is not below the accessor's count " + std::to_string(a.count));
    write(target, values.first + i * element);
  }
}

std::size_t component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

void require_finite_floats(const std::uint8_t* first, std::size_t stride, std::size_t count, std::size_t components,
                           const std::string& where, const std::string& file) {
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t c = 0; c < components; ++c) {
      float v;
      std::memcpy(&v, first + i * stride + c * 4, 4);
      if (!std::isfinite(v)) fail(file, where, "element " + std::to_string(i) + " is not finite (NaN or infinity)");
    }
}

}  // namespace

void check_accessor(const tinygltf::Model& model, int accessor, const std::string& file) {
  const tinygltf::Accessor& a = find_accessor(model, accessor, "/accessors", file);
  const std::string ap = accessor_pointer(accessor);
  const std::size_t size = component_size(a.componentType);
  if (size == 0) fail(file, ap + "/componentType", "unknown component type " + std::to_string(a.componentType));
  const std::size_t components = component_count(a.type);
  if (components == 0) fail(file, ap + "/type", "unknown type");
  const bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (is_float && a.normalized) fail(file, ap + "/normalized", "a FLOAT accessor cannot be normalized");
  // Matrix columns of 1- and 2-byte components are padded to 4 bytes; nothing here reads matrices,
  // so the packed size is the (lenient) bound checked for them.
  const std::size_t element = size * components;
  if (a.bufferView < 0 && a.byteOffset != 0) fail(file, ap + "/byteOffset", "given without a bufferView");
  if (a.bufferView >= 0) {
    const Run run = checked_run(model, a.bufferView, a.byteOffset, a.count, element, size, true, ap, file);
    if (is_float) require_finite_floats(run.first, run.stride, a.count, components, ap, file);
  }
  apply_sparse(model, a, accessor, element, size, file, [&](std::uint32_t, const std::uint8_t* bytes) {
    if (is_float) require_finite_floats(bytes, element, 1, components, ap + "/sparse/values", file);
  });
}

std::vector<glm::vec3> read_positions(const tinygltf::Model& model, int accessor, const std::string& user,
                                      const std::string& file) {
  const tinygltf::Accessor& a = find_accessor(model, accessor, user, file);
  const std::string ap = accessor_pointer(accessor);
  if (a.type != TINYGLTF_TYPE_VEC3) fail(file, ap + "/type", "positions must be VEC3");
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) fail(file, ap + "/componentType", "positions must be FLOAT (5126)");
  constexpr std::size_t element = 12;
  std::vector<glm::vec3> positions(a.count, glm::vec3(0.0f));
  if (a.bufferView >= 0) {  // without a buffer view the data starts as zeros (glTF 3.6.2.1)
    const Run run = checked_run(model, a.bufferView, a.byteOffset, a.count, element, 4, true, ap, file);
    for (std::size_t i = 0; i < a.count; ++i) std::memcpy(&positions[i], run.first + i * run.stride, element);
  }
  apply_sparse(model, a, accessor, element, 4, file,
               [&](std::uint32_t i, const std::uint8_t* bytes) { std::memcpy(&positions[i], bytes, element); });
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!std::isfinite(positions[i].x) || !std::isfinite(positions[i].y) || !std::isfinite(positions[i].z))
      fail(file, ap, "position " + std::to_string(i) + " is not finite (NaN or infinity)");
  return positions;
}

namespace {

float texcoord_component(const std::uint8_t* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return static_cast<float>(*p) / 255.0f;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return static_cast<float>(v) / 65535.0f;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

std::vector<glm::vec2> read_texcoords(const tinygltf::Model& model, int accessor, std::size_t vertex_count,
                                      const std::string& user, const std::string& file) {
  const tinygltf::Accessor& a = find_accessor(model, accessor, user, file);
  const std::string ap = accessor_pointer(accessor);
  if (a.type != TINYGLTF_TYPE_VEC2) fail(file, ap + "/type", "texture coordinates must be VEC2");
  const int type = a.componentType;
  const bool is_float = type == TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (!is_float && !((type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) && a.normalized))
    fail(file, ap + "/componentType", "texture coordinates must be FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
  if (a.count != vertex_count)
    fail(file, ap + "/count", std::to_string(a.count) + " texture coordinates for " + std::to_string(vertex_count) + " positions");
  const std::size_t size = component_size(type);
  const std::size_t element = 2 * size;
  std::vector<glm::vec2> uvs(a.count, glm::vec2(0.0f));
  const auto read = [&](std::size_t i, const std::uint8_t* bytes) {
    uvs[i] = glm::vec2(texcoord_component(bytes, type), texcoord_component(bytes + size, type));
  };
  if (a.bufferView >= 0) {  // without a buffer view the data starts as zeros (glTF 3.6.2.1)
    const Run run = checked_run(model, a.bufferView, a.byteOffset, a.count, element, size, true, ap, file);
    for (std::size_t i = 0; i < a.count; ++i) read(i, run.first + i * run.stride);
  }
  apply_sparse(model, a, accessor, element, size, file, read);
  for (std::size_t i = 0; i < uvs.size(); ++i)
    if (!std::isfinite(uvs[i].x) || !std::isfinite(uvs[i].y))
      fail(file, ap, "texture coordinate " + std::to_string(i) + " is not finite (NaN or infinity)");
  return uvs;
}

std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int accessor, std::size_t vertex_count,
                                        const std::string& user, const std::string& file) {
  const tinygltf::Accessor& a = find_accessor(model, accessor, user, file);
  const std::string ap = accessor_pointer(accessor);
  if (a.type != TINYGLTF_TYPE_SCALAR) fail(file, ap + "/type", "indices must be SCALAR");
  if (!is_index_type(a.componentType))
    fail(file, ap + "/componentType", "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  const std::size_t size = component_size(a.componentType);
  std::vector<std::uint32_t> indices(a.count, 0);
  if (a.bufferView >= 0) {  // without a buffer view the data starts as zeros (glTF 3.6.2.1)
    const Run run = checked_run(model, a.bufferView, a.byteOffset, a.count, size, size, false, ap, file);
    for (std::size_t i = 0; i < a.count; ++i) indices[i] = read_index(run.first + i * size, a.componentType);
  }
  apply_sparse(model, a, accessor, size, size, file,
               [&](std::uint32_t i, const std::uint8_t* bytes) { indices[i] = read_index(bytes, a.componentType); });
  // The largest value of the type is the primitive-restart marker, which glTF forbids.
  const std::uint32_t restart = size == 1 ? 0xFFu : size == 2 ? 0xFFFFu : 0xFFFFFFFFu;
  for (std::size_t i = 0; i < indices.size(); ++i)
    if (indices[i] == restart) fail(file, ap, "index " + std::to_string(i) + " is the primitive-restart value " + std::to_string(restart));
  for (std::size_t i = 0; i < indices.size(); ++i)
    if (indices[i] >= vertex_count)
      fail(file, ap, "index " + std::to_string(i) + " is " + std::to_string(indices[i]) + ", not below the vertex count " +
                         std::to_string(vertex_count));
  return indices;
}

}  // namespace sks::gltf

namespace sks::gltf {

namespace {

// One component as a number: normalized integers mapped to 0..1 or -1..1 (glTF 3.11), others as stored.
double component_value(const std::uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<std::int8_t>(*p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

std::optional<AccessorValues> read_values(const tinygltf::Model& model, int accessor, const std::string& file) {
  const tinygltf::Accessor& a = find_accessor(model, accessor, "/accessors", file);
  const std::size_t size = component_size(a.componentType);
  const std::size_t components = component_count(a.type);
  if (size == 0 || components == 0) return std::nullopt;
  if (lies_in_unloaded_buffer(model, a)) return std::nullopt;
  AccessorValues out;
  out.components = components;
  out.values.assign(a.count * components, 0.0);
  const std::size_t element = size * components;
  const auto read = [&](std::size_t i, const std::uint8_t* bytes) {
    for (std::size_t c = 0; c < components; ++c) out.values[i * components + c] = component_value(bytes + c * size, a.componentType, a.normalized);
  };
  if (a.bufferView >= 0) {
    const Run run = checked_run(model, a.bufferView, a.byteOffset, a.count, element, size, true, accessor_pointer(accessor), file);
    for (std::size_t i = 0; i < a.count; ++i) read(i, run.first + i * run.stride);
  }
  apply_sparse(model, a, accessor, element, size, file, read);
  return out;
}

}  // namespace sks::gltf

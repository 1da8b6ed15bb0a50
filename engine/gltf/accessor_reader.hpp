#pragma once
// Reads the accessors a triangle mesh needs, positions, texture coordinates and indices, checking what
// tinygltf 2.7 leaves unchecked: accessor, buffer-view and buffer indices, component types and
// element types, strides, alignment, every byte range against what is really there, sparse
// substitutions, finite positions and indices below the vertex count. Faults name the JSON
// pointer of the object at fault, e.g. "/accessors/3: byteOffset + ... exceeds bufferView 2".

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <tiny_gltf.h>

namespace sks::gltf {

// True when the buffer view and its buffer exist but the buffer holds no data (it could not be
// loaded, or has none): what lies there cannot be read or checked against the data.
bool in_unloaded_buffer(const tinygltf::Model& model, int view);

// The same for any of an accessor's views (its own and its sparse substitutions').
bool lies_in_unloaded_buffer(const tinygltf::Model& model, const tinygltf::Accessor& accessor);

// Any buffer view: its buffer exists and holds it, its stride is allowed.
void check_buffer_view(const tinygltf::Model& model, int view, const std::string& file);

// Any accessor, whatever it holds: types, ranges, alignment, sparse data, and every float finite.
void check_accessor(const tinygltf::Model& model, int accessor, const std::string& file);

// `user` is the pointer that referred to the accessor (for "does not exist" faults).
std::vector<glm::vec3> read_positions(const tinygltf::Model& model, int accessor, const std::string& user,
                                      const std::string& file);

// TEXCOORD_n: FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT, VEC2; exactly `vertex_count`.
std::vector<glm::vec2> read_texcoords(const tinygltf::Model& model, int accessor, std::size_t vertex_count,
                                      const std::string& user, const std::string& file);

// Every component of an accessor of any type, as numbers (normalized integers mapped as glTF
// says), element by element; matrices column by column, read as if packed (what is checked
// with them, inverse bind matrices, are FLOAT).
struct AccessorValues {
  std::vector<double> values;
  std::size_t components = 1;
  std::size_t count() const { return values.size() / components; }
  double at(std::size_t element, std::size_t component) const { return values[element * components + component]; }
};

// Nothing when the accessor's type is unknown or its buffer holds no data; throws GltfError for a
// fault in its layout (check_accessor's).
std::optional<AccessorValues> read_values(const tinygltf::Model& model, int accessor, const std::string& file);

std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int accessor, std::size_t vertex_count,
                                        const std::string& user, const std::string& file);

}  // namespace sks::gltf

#pragma once
// Field-wise hashing of component values. A component lists its hashed members in
// `static constexpr auto fields()` returning a tuple of member pointers; every member that changes
// the future of the simulation must be listed. Supported member types: arithmetic, enums, Entity,
// GLM vectors and matrices, std::string, std::vector and std::array of supported types, and nested structs
// that list their own fields().

#include <array>
#include <concepts>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/mat4x4.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/core/state_hasher.hpp"
#include "engine/ecs/entity.hpp"

// Hashing runs once per value per tick; a call per field would cost more than the mixing.
#define SKS_HASH_INLINE __attribute__((always_inline)) inline

namespace sks::ecs {

template <class T>
concept HasFields = requires { T::fields(); };

template <class T>
SKS_HASH_INLINE void hash_value(StateHasher& h, const T& value);
template <glm::length_t L, class V, glm::qualifier Q>
SKS_HASH_INLINE void hash_container(StateHasher& h, const glm::vec<L, V, Q>& v);
template <class V, glm::qualifier Q>
SKS_HASH_INLINE void hash_container(StateHasher& h, const glm::qua<V, Q>& q);
template <glm::length_t C, glm::length_t R, class V, glm::qualifier Q>
SKS_HASH_INLINE void hash_container(StateHasher& h, const glm::mat<C, R, V, Q>& m);
template <class V>
SKS_HASH_INLINE void hash_container(StateHasher& h, const std::vector<V>& items);
template <class V, std::size_t N>
SKS_HASH_INLINE void hash_container(StateHasher& h, const std::array<V, N>& items);
SKS_HASH_INLINE void hash_container(StateHasher& h, const std::string& text);

namespace detail {

template <class T>
SKS_HASH_INLINE void hash_scalar(StateHasher& h, T value) {
  if constexpr (std::is_same_v<T, bool>) {
    h.add_u32(value ? 1u : 0u);
  } else if constexpr (std::is_enum_v<T>) {
    hash_scalar(h, static_cast<std::underlying_type_t<T>>(value));
  } else if constexpr (std::is_same_v<T, float>) {
    h.add_f32(value);
  } else if constexpr (std::is_same_v<T, double>) {
    h.add_f64(value);
  } else if constexpr (std::is_integral_v<T> && sizeof(T) <= 4) {
    h.add_u32(static_cast<std::uint32_t>(value));
  } else if constexpr (std::is_integral_v<T> && sizeof(T) == 8) {
    h.add_u64(static_cast<std::uint64_t>(value));
  } else {
    static_assert(sizeof(T) == 0, "hash_value: unsupported scalar type");
  }
}

}  // namespace detail

template <class T>
SKS_HASH_INLINE void hash_value(StateHasher& h, const T& value) {
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    detail::hash_scalar(h, value);
  } else if constexpr (std::is_same_v<T, Entity>) {
    h.add_u32(value.index);
    h.add_u32(value.generation);
  } else if constexpr (HasFields<T>) {
    std::apply([&](auto... member) { (hash_value(h, value.*member), ...); }, T::fields());
  } else {
    hash_container(h, value);
  }
}

template <glm::length_t L, class V, glm::qualifier Q>
SKS_HASH_INLINE void hash_container(StateHasher& h, const glm::vec<L, V, Q>& v) {
  glm::length_t i = 0;
  if constexpr (std::is_same_v<V, float>)
    for (; i + 1 < L; i += 2) h.add_f32_pair(v[i], v[i + 1]);
  for (; i < L; ++i) hash_value(h, v[i]);
}

template <class V, glm::qualifier Q>
SKS_HASH_INLINE void hash_container(StateHasher& h, const glm::qua<V, Q>& q) {
  for (glm::length_t i = 0; i < 4; ++i) hash_value(h, q[i]);
}

template <glm::length_t C, glm::length_t R, class V, glm::qualifier Q>
SKS_HASH_INLINE void hash_container(StateHasher& h, const glm::mat<C, R, V, Q>& m) {
  for (glm::length_t c = 0; c < C; ++c) hash_container(h, m[c]);
}

template <class V>
SKS_HASH_INLINE void hash_container(StateHasher& h, const std::vector<V>& items) {
  h.add_u64(items.size());
  for (const V& item : items) hash_value(h, item);
}

template <class V, std::size_t N>
SKS_HASH_INLINE void hash_container(StateHasher& h, const std::array<V, N>& items) {
  for (const V& item : items) hash_value(h, item);
}

SKS_HASH_INLINE void hash_container(StateHasher& h, const std::string& text) {
  h.add_u64(text.size());
  for (char c : text) h.add_u32(static_cast<unsigned char>(c));
}

// A component type: plain data with a stable id (never reused, recorded in journals), a name for
// messages, and its hashed fields.
template <class T>
concept Component = HasFields<T> && requires {
  { T::component_id } -> std::convertible_to<std::uint16_t>;
  { T::component_name } -> std::convertible_to<const char*>;
} && std::is_copy_constructible_v<T>;

}  // namespace sks::ecs

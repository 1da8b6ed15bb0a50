#pragma once
// Key codes. The values are GLFW's (printable keys are their upper-case ASCII code), so the
// platform passes them through unchanged and the simulation needs no GLFW header.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sks::input::key {
inline constexpr std::int32_t space = 32;
inline constexpr std::int32_t escape = 256;
inline constexpr std::int32_t enter = 257;
inline constexpr std::int32_t tab = 258;
inline constexpr std::int32_t backspace = 259;
inline constexpr std::int32_t insert = 260;
inline constexpr std::int32_t delete_ = 261;
inline constexpr std::int32_t right = 262;
inline constexpr std::int32_t left = 263;
inline constexpr std::int32_t down = 264;
inline constexpr std::int32_t up = 265;
inline constexpr std::int32_t page_up = 266;
inline constexpr std::int32_t page_down = 267;
inline constexpr std::int32_t home = 268;
inline constexpr std::int32_t end = 269;
inline constexpr std::int32_t f1 = 290;  // f1..f12 are consecutive
inline constexpr std::int32_t last = 348;
}  // namespace sks::input::key

namespace sks::input {

// "Z", "z", "7", "escape", "f5", "pageup"... -> code; nullopt for an unknown name.
std::optional<std::int32_t> key_from_name(std::string_view name);
// The inverse, for scripts written back and for messages.
std::string key_name(std::int32_t code);

}  // namespace sks::input

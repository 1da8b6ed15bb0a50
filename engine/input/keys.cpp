#include "engine/input/keys.hpp"

#include <array>
#include <cctype>
#include <utility>

namespace sks::input {

namespace {
constexpr std::array<std::pair<std::string_view, std::int32_t>, 15> named_keys{{
    {"space", key::space},     {"escape", key::escape},     {"enter", key::enter},
    {"tab", key::tab},         {"backspace", key::backspace}, {"insert", key::insert},
    {"delete", key::delete_},  {"right", key::right},       {"left", key::left},
    {"down", key::down},       {"up", key::up},             {"pageup", key::page_up},
    {"pagedown", key::page_down}, {"home", key::home},      {"end", key::end},
}};

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}
}  // namespace

std::optional<std::int32_t> key_from_name(std::string_view name) {
  if (name.size() == 1) {
    const auto c = static_cast<unsigned char>(std::toupper(static_cast<unsigned char>(name[0])));
    if (std::isalnum(c)) return static_cast<std::int32_t>(c);
    return std::nullopt;
  }
  const std::string wanted = lower(name);
  for (const auto& [key_name_text, code] : named_keys)
    if (wanted == key_name_text) return code;
  // "key65": any GLFW key code by number, as key_name() writes the keys without a name.
  if (wanted.size() > 3 && wanted.compare(0, 3, "key") == 0) {
    int n = 0;
    for (std::size_t i = 3; i < wanted.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(wanted[i]))) return std::nullopt;
      n = n * 10 + (wanted[i] - '0');
      if (n > key::last) return std::nullopt;
    }
    return n;
  }
  if (wanted.size() >= 2 && wanted[0] == 'f') {
    int n = 0;
    for (std::size_t i = 1; i < wanted.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(wanted[i]))) return std::nullopt;
      n = n * 10 + (wanted[i] - '0');
      if (n > 12) return std::nullopt;
    }
    if (n >= 1) return key::f1 + n - 1;
  }
  return std::nullopt;
}

std::string key_name(std::int32_t code) {
  if ((code >= '0' && code <= '9') || (code >= 'A' && code <= 'Z')) return std::string(1, static_cast<char>(code));
  for (const auto& [name, value] : named_keys)
    if (value == code) return std::string(name);
  if (code >= key::f1 && code < key::f1 + 12) return "f" + std::to_string(code - key::f1 + 1);
  return "key" + std::to_string(code);
}

}  // namespace sks::input

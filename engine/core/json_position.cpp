#include "engine/core/json_position.hpp"

#include <vector>

namespace sks {

namespace {

struct Level {
  bool array = false;
  std::size_t index = 0;
  std::string key;
  bool expecting_key = false;
};

// From the opening quote at `i`, past the closing one; the raw text between them in `out`.
std::size_t skip_string(std::string_view text, std::size_t i, std::string* out) {
  for (++i; i < text.size() && text[i] != '"'; ++i) {
    if (text[i] == '\\') ++i;
    else if (out != nullptr) *out += text[i];
  }
  return i;
}

bool is_delimiter(char c) { return c == ',' || c == ':' || c == '[' || c == ']' || c == '{' || c == '}' || c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

std::string pointer_at(std::string_view text, std::size_t offset) {
  std::vector<Level> levels;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    switch (text[i]) {
      case '"':
        if (!levels.empty() && !levels.back().array && levels.back().expecting_key) {
          levels.back().key.clear();
          i = skip_string(text, i, &levels.back().key);
        } else {
          i = skip_string(text, i, nullptr);
        }
        break;
      case '{': levels.push_back({false, 0, "", true}); break;
      case '[': levels.push_back({true, 0, "", false}); break;
      case '}':
      case ']':
        if (!levels.empty()) levels.pop_back();
        break;
      case ':':
        if (!levels.empty()) levels.back().expecting_key = false;
        break;
      case ',':
        if (!levels.empty()) {
          if (levels.back().array) ++levels.back().index;
          else levels.back().expecting_key = true;
        }
        break;
      default: break;
    }
  }
  std::string pointer;
  for (const Level& level : levels) {
    if (!level.array && level.expecting_key) break;  // between members: the object itself
    pointer += "/" + (level.array ? std::to_string(level.index) : json_pointer_token(level.key));
  }
  return pointer;
}

std::size_t find_value_token(std::string_view text, std::string_view token) {
  if (token.empty()) return std::string_view::npos;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '"') {
      i = skip_string(text, i, nullptr);
      continue;
    }
    if (text.compare(i, token.size(), token) == 0 && (i == 0 || is_delimiter(text[i - 1])) &&
        (i + token.size() == text.size() || is_delimiter(text[i + token.size()])))
      return i;
  }
  return std::string_view::npos;
}

std::size_t json_value_count(std::string_view text) {
  std::size_t count = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') i = skip_string(text, i, nullptr);
    else if (c == ',' || c == '[' || c == '{') ++count;
  }
  return count;
}

std::string json_over_limits(std::string_view text, std::size_t max_bytes, std::size_t max_values, std::string_view what) {
  if (text.size() > max_bytes)
    return std::to_string(text.size()) + " bytes; " + std::string(what) + " is at most " + std::to_string(max_bytes >> 20) + " MiB";
  if (const std::size_t values = json_value_count(text); values > max_values)
    return "about " + std::to_string(values) + " JSON values; " + std::string(what) + " holds at most " + std::to_string(max_values);
  return {};
}

std::string json_pointer_token(std::string_view name) {
  std::string out;
  for (const char c : name) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

std::string number_overflow_fault(std::string_view text, const std::string& what) {
  if (what.size() < 2 || what.back() != '\'') return {};
  const std::size_t open = what.rfind('\'', what.size() - 2);
  if (open == std::string::npos) return {};
  const std::string token = what.substr(open + 1, what.size() - open - 2);
  const std::size_t at = find_value_token(text, token);
  if (at == std::string_view::npos) return {};
  const std::string pointer = pointer_at(text, at);
  return (pointer.empty() ? "/" : pointer) + ": " + token + " is beyond the range of a number";
}

}  // namespace sks

#include "engine/gltf/json_span.hpp"

namespace sks::gltf {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::size_t skip_space(std::string_view text, std::size_t i) {
  while (i < text.size() && is_space(text[i])) ++i;
  return i;
}

// From the opening quote at `i` to one past the closing one; the raw (unescaped-as-written) text in `raw`.
std::size_t skip_string(std::string_view text, std::size_t i, std::string_view* raw = nullptr) {
  const std::size_t first = i + 1;
  for (++i; i < text.size() && text[i] != '"'; ++i)
    if (text[i] == '\\') ++i;
  if (raw != nullptr) *raw = text.substr(first, i - first);
  return i + 1;
}

// One past the value that starts at `i`.
std::size_t skip_value(std::string_view text, std::size_t i) {
  if (i >= text.size()) return i;
  if (text[i] == '"') return skip_string(text, i);
  if (text[i] == '{' || text[i] == '[') {
    int depth = 0;
    for (; i < text.size(); ++i) {
      const char c = text[i];
      if (c == '"') {
        i = skip_string(text, i) - 1;
      } else if (c == '{' || c == '[') {
        ++depth;
      } else if (c == '}' || c == ']') {
        if (--depth == 0) return i + 1;
      }
    }
    return i;
  }
  while (i < text.size() && !is_space(text[i]) && text[i] != ',' && text[i] != '}' && text[i] != ']') ++i;
  return i;
}

struct Member {
  std::string_view key;
  JsonSpan value;
};

std::vector<Member> members(std::string_view text, JsonSpan object) {
  std::vector<Member> out;
  if (object.end <= object.begin || text[object.begin] != '{') return out;
  std::size_t i = skip_space(text, object.begin + 1);
  while (i < object.end && text[i] == '"') {
    Member m;
    i = skip_space(text, skip_string(text, i, &m.key));
    i = skip_space(text, i + 1);  // the colon
    m.value = {i, skip_value(text, i)};
    out.push_back(m);
    i = skip_space(text, m.value.end);
    if (i < object.end && text[i] == ',') i = skip_space(text, i + 1);
  }
  return out;
}

}  // namespace

// A key given twice counts as its last value, as the parser takes it.
std::optional<JsonSpan> find_member(std::string_view text, JsonSpan object, std::string_view key) {
  std::optional<JsonSpan> found;
  for (const Member& m : members(text, object))
    if (m.key == key) found = m.value;
  return found;
}

std::vector<JsonSpan> array_elements(std::string_view text, JsonSpan array) {
  std::vector<JsonSpan> out;
  if (array.end <= array.begin || text[array.begin] != '[') return out;
  std::size_t i = skip_space(text, array.begin + 1);
  while (i < array.end && text[i] != ']') {
    const JsonSpan element{i, skip_value(text, i)};
    out.push_back(element);
    i = skip_space(text, element.end);
    if (i < array.end && text[i] == ',') i = skip_space(text, i + 1);
  }
  return out;
}

JsonSpan document_span(std::string_view text) {
  const std::size_t begin = skip_space(text, 0);
  return {begin, skip_value(text, begin)};
}

std::string with_member(std::string_view text, JsonSpan object, std::string_view member, std::string_view value_json) {
  const std::vector<Member> all = members(text, object);
  std::string out(text);
  if (const std::optional<JsonSpan> current = find_member(text, object, member))
    return out.replace(current->begin, current->end - current->begin, value_json);
  const std::string entry = "\"" + std::string(member) + "\": " + std::string(value_json);
  if (all.empty()) return out.insert(object.begin + 1, entry);
  // Indented as the first member is: the whitespace between the brace and its key.
  const std::size_t first_key = skip_space(text, object.begin + 1);
  const std::string_view indent = text.substr(object.begin + 1, first_key - object.begin - 1);
  return out.insert(all.back().value.end, "," + std::string(indent.empty() ? " " : indent) + entry);
}

}  // namespace sks::gltf

#include "engine/gltf/confined_files.hpp"

#include <system_error>

#include "engine/core/atomic_file.hpp"
#include "engine/core/hex.hpp"
#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {

namespace {

namespace fs = std::filesystem;


// RFC 3986 scheme: a letter, then letters, digits, '+', '-' or '.', then ':'.
bool has_scheme(const std::string& uri) {
  if (uri.empty() || !((uri[0] >= 'a' && uri[0] <= 'z') || (uri[0] >= 'A' && uri[0] <= 'Z'))) return false;
  for (char c : uri) {
    if (c == ':') return true;
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return false;
}

// `C:\...` or `C:/...`: a drive letter, not a URI scheme.
bool is_windows_path(const std::string& uri) {
  return uri.size() >= 3 && ((uri[0] >= 'a' && uri[0] <= 'z') || (uri[0] >= 'A' && uri[0] <= 'Z')) && uri[1] == ':' &&
         (uri[2] == '\\' || uri[2] == '/');
}

// Resolves symbolic links as far as the path exists; true when the result lies in `folder`.
bool inside(const fs::path& folder, const std::string& path) {
  if (folder.empty()) return false;
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(fs::path(path), error);
  if (error) return false;
  auto f = folder.begin();
  auto p = resolved.begin();
  for (; f != folder.end(); ++f, ++p)
    if (p == resolved.end() || *f != *p) return false;
  return p != resolved.end();
}

}  // namespace

bool lies_inside(const fs::path& folder, const std::string& path) { return inside(folder, path); }

std::string percent_decoded(const std::string& uri) {
  std::string decoded;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    const int hi = uri[i] == '%' && i + 2 < uri.size() ? hex_digit(uri[i + 1]) : -1;
    const int lo = hi >= 0 ? hex_digit(uri[i + 2]) : -1;
    if (lo < 0) {
      decoded += uri[i];
      continue;
    }
    decoded += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return decoded;
}

std::string uri_syntax_fault(const std::string& uri) {
  if (uri.rfind("data:", 0) == 0) return "";
  for (std::size_t i = 0; i < uri.size(); ++i)
    if (uri[i] == '%' && (i + 2 >= uri.size() || hex_digit(uri[i + 1]) < 0 || hex_digit(uri[i + 2]) < 0))
      return "malformed percent escape in the URI";
  return "";
}

std::string uri_fault(const std::string& uri) {
  if (uri.rfind("data:", 0) == 0) return "";
  if (std::string syntax = uri_syntax_fault(uri); !syntax.empty()) return syntax;
  const std::string decoded = percent_decoded(uri);
  if (decoded.empty()) return "empty URI";
  if (is_windows_path(decoded)) return "'" + uri + "' is an absolute Windows path; only paths relative to the file are read";
  if (has_scheme(decoded)) return "'" + uri + "' is a URL; only paths relative to the file are read";
  if (decoded[0] == '/' || decoded.find('\\') != std::string::npos)
    return "'" + uri + "' is an absolute or Windows path; only paths relative to the file are read";
  if (decoded.find('\0') != std::string::npos) return "the URI holds a NUL character";
  for (const fs::path& part : fs::path(decoded))
    if (part == "..") return "'" + uri + "' leaves the file's folder (..)";
  return "";
}

void check_uri_syntax(const std::string& uri, const std::string& file, const std::string& pointer) {
  if (const std::string fault = uri_syntax_fault(uri); !fault.empty()) fail(file, pointer, fault);
}

void check_uri(const std::string& uri, const std::string& file, const std::string& pointer) {
  if (const std::string fault = uri_fault(uri); !fault.empty()) fail(file, pointer, fault);
}

}  // namespace sks::gltf

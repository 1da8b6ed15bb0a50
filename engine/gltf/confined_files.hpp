#pragma once
// The only files a glTF may make the loader read: relative paths inside the glTF's own folder.
// URIs are checked before any file is opened (no scheme, no absolute path, no `..`, after
// percent-decoding), and a path whose resolution (symbolic links followed) leaves the folder is
// refused.

#include <filesystem>
#include <string>

namespace sks::gltf {

// Why `uri` is neither a data: URI nor a safe relative path; empty when it is one of them.
std::string uri_fault(const std::string& uri);

// Throws GltfError "file: pointer: why" unless `uri` is a data: URI or a safe relative path.
void check_uri(const std::string& uri, const std::string& file, const std::string& pointer);

// Throws unless every %XX escape of `uri` is well formed (data: URIs are not checked).
void check_uri_syntax(const std::string& uri, const std::string& file, const std::string& pointer);

// `uri` with its %XX escapes decoded (check_uri first: it refuses malformed escapes).
std::string percent_decoded(const std::string& uri);

// True when `path`, with its symbolic links resolved as far as it exists, lies in `folder`
// (canonical).
bool lies_inside(const std::filesystem::path& folder, const std::string& path);

// The folder external files may come from; an empty folder allows none (bytes loaded from memory).
struct ConfinedFolder {
  std::filesystem::path folder;  // canonical
  std::size_t max_file_bytes = std::size_t{1} << 30;
};

}  // namespace sks::gltf

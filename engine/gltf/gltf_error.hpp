#pragma once
// The one error a glTF file gets: the file, then where in it (a JSON pointer such as
// `/accessors/3`, or `byte 20` inside a GLB container), then what is wrong.

#include <stdexcept>
#include <string>

namespace sks::gltf {

class GltfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws "file: place: what"; an empty place reads as the whole document ("/").
[[noreturn]] inline void fail(const std::string& file, const std::string& place, const std::string& what) {
  throw GltfError(file + ": " + (place.empty() ? std::string("/") : place) + ": " + what);
}

}  // namespace sks::gltf

#pragma once
// The GPU textures of the scene's materials: each image is decoded (OpenImageIO), uploaded as
// its sRGB-encoded bytes with mipmaps (the shader decodes) and kept, once per image content and wrap modes, however many materials and
// buildings use it. An image that cannot be decoded is drawn as no texture and warned about once.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <glm/vec4.hpp>

#include "components/scene_mesh.hpp"
#include "engine/gfx/gl.hpp"
#include "engine/gfx/gl_objects.hpp"

namespace sks::render {

class TextureLibrary {
 public:
  explicit TextureLibrary(const gl::Api& api) : api_(api) {}

  // The GL texture for `texture`, decoded and uploaded on first use; 0 for no texture or one whose
  // image cannot be decoded.
  GLuint texture(const SurfaceTexture& texture);
  // The texture's mean colour, linear RGBA (white for none): what it looks like from far away.
  glm::vec4 mean_colour(const SurfaceTexture& texture);

  // Messages about images that could not be decoded, each once; cleared by the call.
  std::vector<std::string> take_warnings();
  std::size_t decode_count() const { return decode_count_; }

 private:
  struct Entry {
    explicit Entry(const gl::Api& api) : texture(api) {}
    gfx::Texture texture;
    bool usable = false;
    glm::vec4 mean{1.0f};
  };
  using Key = std::tuple<std::uint64_t, std::uint16_t, std::uint16_t>;

  Entry* entry(const SurfaceTexture& texture);
  void upload(const SurfaceTexture& texture, Entry& entry);

  const gl::Api& api_;
  std::map<Key, std::unique_ptr<Entry>> entries_;
  std::vector<std::string> warnings_;
  std::size_t decode_count_ = 0;
};

}  // namespace sks::render

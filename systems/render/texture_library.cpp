#include "systems/render/texture_library.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/gfx/image_io.hpp"

namespace sks::render {

namespace {

float linear_from_srgb(std::uint8_t byte) {
  const float c = static_cast<float>(byte) / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

glm::vec4 mean_linear_colour(const gfx::Rgba8Image& image) {
  float table[256];
  for (int i = 0; i < 256; ++i) table[i] = linear_from_srgb(static_cast<std::uint8_t>(i));
  glm::dvec4 sum(0.0);
  for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4)
    sum += glm::dvec4(table[image.pixels[i]], table[image.pixels[i + 1]], table[image.pixels[i + 2]], image.pixels[i + 3] / 255.0);
  const double count = static_cast<double>(image.pixels.size() / 4);
  return count > 0.0 ? glm::vec4(sum / count) : glm::vec4(1.0f);
}

}  // namespace

GLuint TextureLibrary::texture(const SurfaceTexture& texture) {
  Entry* found = entry(texture);
  return found != nullptr && found->usable ? found->texture.id() : 0;
}

glm::vec4 TextureLibrary::mean_colour(const SurfaceTexture& texture) {
  Entry* found = entry(texture);
  return found != nullptr && found->usable ? found->mean : glm::vec4(1.0f);
}

std::vector<std::string> TextureLibrary::take_warnings() {
  std::vector<std::string> out;
  out.swap(warnings_);
  return out;
}

TextureLibrary::Entry* TextureLibrary::entry(const SurfaceTexture& texture) {
  if (texture.image == nullptr) return nullptr;
  const Key key{texture.image_hash, texture.wrap_s, texture.wrap_t};
  auto found = entries_.find(key);
  if (found == entries_.end()) {
    found = entries_.emplace(key, std::make_unique<Entry>(api_)).first;
    upload(texture, *found->second);
  }
  return found->second.get();
}

void TextureLibrary::upload(const SurfaceTexture& texture, Entry& entry) {
  gfx::Rgba8Image image;
  try {
    image = gfx::decode_image_rgba8(texture.image->bytes, texture.image->name);
  } catch (const std::runtime_error& e) {
    warnings_.push_back(std::string(e.what()) + "; drawn without it");
    return;
  }
  ++decode_count_;
  entry.mean = mean_linear_colour(image);
  // Uploads happen mid-frame, on whichever unit is active: what is bound there stays bound.
  GLint bound = 0;
  api_.GetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  api_.BindTexture(GL_TEXTURE_2D, entry.texture.id());
  api_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // glTF's texture coordinates start at the image's top-left, as its rows are stored: no flip.
  // Stored as they are encoded; the shader decodes sRGB (systems/render/scene_shaders.hpp).
  api_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  api_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  api_.GenerateMipmap(GL_TEXTURE_2D);
  // Trilinear: the nearest level alone would save llvmpipe a tenth of a textured frame, but its
  // level switches as a building turns away pop and shimmer.
  api_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  api_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  api_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, texture.wrap_s);
  api_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, texture.wrap_t);
  api_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
  entry.usable = true;
  gl::check_error(api_, "texture upload");
}

}  // namespace sks::render

// The image codec module (image_codec.hpp): every use of OpenImageIO in the program is here.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/gfx/image_codec.hpp"
#include "engine/gfx/image_errors.hpp"

namespace sks::gfx {

namespace {

std::string oiio_message(const std::string& message) {
  return message.empty() ? std::string("no reason given by OpenImageIO") : message;
}

// Encodes into memory; the caller writes the bytes (write_file_atomically): OIIO's PNG writer does
// not report a failed write (a full disk gave a truncated file and success), so no file is ever
// written by OIIO itself. `format`: an OIIO format name.
std::vector<std::uint8_t> encode(const std::filesystem::path& path, const char* format, int width, int height, bool is_float,
                                 const void* data) {
  const OIIO::TypeDesc type = is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  std::unique_ptr<OIIO::ImageOutput> output = OIIO::ImageOutput::create(format);
  if (!output)
    throw file_error(path, std::string("OpenImageIO cannot write ") + format + ": " + oiio_message(OIIO::geterror()));
  if (!output->supports("ioproxy"))
    throw file_error(path, std::string("this OpenImageIO cannot write ") + format + " to memory; " + what_is_kept(path));
  OIIO::Filesystem::IOVecOutput memory;
  OIIO::ImageSpec spec(width, height, 4, type);
  // Our alpha is straight; without this OIIO takes it as premultiplied and divides it out on
  // the way to PNG, which changes the colour of every translucent pixel.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  output->set_ioproxy(&memory);
  if (!output->open(path.string(), spec))
    throw file_error(path, std::string("cannot start writing ") + format + ": " + oiio_message(output->geterror()));
  const bool written = output->write_image(type, data);
  const bool closed = output->close();
  if (!written || !closed)
    throw file_error(path, "encoding failed, " + what_is_kept(path) + ": " + oiio_message(output->geterror()));
  return {memory.buffer().begin(), memory.buffer().end()};
}

struct OpenedImage {
  std::unique_ptr<OIIO::ImageInput> input;
  int width = 0;
  int height = 0;
  int channels = 0;
};

OpenedImage open_image(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw file_error(path, std::filesystem::exists(path, error) ? "is not a regular file" : "no such file");
  OpenedImage image;
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // give straight alpha back as stored, not premultiplied
  image.input = OIIO::ImageInput::open(path.string(), &config);
  if (!image.input) throw file_error(path, "cannot read the image: " + oiio_message(OIIO::geterror()));
  const OIIO::ImageSpec& spec = image.input->spec();
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0)
    throw file_error(path, "the image has no pixels");
  return image;
}

constexpr int max_decoded_side = 16384;
constexpr long long max_decoded_pixels = 8192LL * 8192LL;  // 256 MiB of RGBA8

bool starts_with(std::span<const std::uint8_t> bytes, std::string_view magic, std::size_t at = 0) {
  if (bytes.size() < at + magic.size()) return false;
  for (std::size_t i = 0; i < magic.size(); ++i)
    if (bytes[at + i] != static_cast<std::uint8_t>(magic[i])) return false;
  return true;
}

// A file name whose extension makes OpenImageIO pick the reader the bytes need; empty if none.
std::string format_file_name(std::span<const std::uint8_t> bytes) {
  if (starts_with(bytes, "\x89PNG\r\n\x1a\n")) return "image.png";
  if (starts_with(bytes, "\xff\xd8\xff")) return "image.jpg";
  if (starts_with(bytes, "RIFF") && starts_with(bytes, "WEBP", 8)) return "image.webp";
  if (starts_with(bytes, "BM")) return "image.bmp";
  if (starts_with(bytes, "GIF8")) return "image.gif";
  if (starts_with(bytes, "\x76\x2f\x31\x01")) return "image.exr";
  if (starts_with(bytes, "#?")) return "image.hdr";
  if (bytes.size() >= 18 && (bytes[2] == 2 || bytes[2] == 10 || bytes[2] == 3 || bytes[2] == 11)) return "image.tga";
  return {};
}

template <class T>
std::vector<T> read_channels(const std::filesystem::path& path, OpenedImage& image, OIIO::TypeDesc type) {
  std::vector<T> values(pixel_count(image.width, image.height) * static_cast<std::size_t>(image.channels));
  if (!image.input->read_image(0, 0, 0, image.channels, type, values.data()))
    throw file_error(path, "cannot read the pixels: " + oiio_message(image.input->geterror()));
  return values;
}

// 1 channel: grey; 2: grey and alpha; 3: RGB; 4 or more: RGBA and the rest dropped.
template <class T>
std::vector<T> expand_to_rgba(const std::vector<T>& values, std::size_t pixels, int channels, T opaque) {
  const std::size_t stride = static_cast<std::size_t>(channels);
  std::vector<T> rgba(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    const T* in = values.data() + i * stride;
    T* out = rgba.data() + i * 4;
    const bool grey = channels <= 2;
    out[0] = in[0];
    out[1] = grey ? in[0] : in[1];
    out[2] = grey ? in[0] : in[2];
    out[3] = channels == 2 ? in[1] : (channels >= 4 ? in[3] : opaque);
  }
  return rgba;
}

Rgba8Image read_rgba8(const std::filesystem::path& path) {
  OpenedImage image = open_image(path);
  const std::vector<std::uint8_t> values = read_channels<std::uint8_t>(path, image, OIIO::TypeDesc::UINT8);
  return {image.width, image.height,
          expand_to_rgba<std::uint8_t>(values, pixel_count(image.width, image.height), image.channels, 255)};
}

Rgba8Image decode_rgba8(std::span<const std::uint8_t> bytes, const std::string& name) {
  const std::string format = format_file_name(bytes);
  if (format.empty()) throw std::runtime_error(name + ": not an image format this program reads (PNG, JPEG, WebP, ...)");
  OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  // OpenImageIO 2.4's readers take the proxy from this hint (the pointer's address, as its docs say).
  void* proxy = &memory;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  OpenedImage image;
  // The reader the first bytes call for, and only it: open() would go on to try every other format.
  image.input = OIIO::ImageInput::create(format, false, &config, &memory);
  if (!image.input) throw std::runtime_error(name + ": cannot decode the image: " + oiio_message(OIIO::geterror()));
  OIIO::ImageSpec opened;
  if (!image.input->open(format, opened, config))
    throw std::runtime_error(name + ": cannot decode the image: " + oiio_message(image.input->geterror()));
  const OIIO::ImageSpec& spec = image.input->spec();
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0) throw std::runtime_error(name + ": the image has no pixels");
  if (image.width > max_decoded_side || image.height > max_decoded_side ||
      static_cast<long long>(image.width) * image.height > max_decoded_pixels)
    throw std::runtime_error(name + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                             " pixels is larger than a texture may be (16384 a side, 8192x8192 in all)");
  const std::vector<std::uint8_t> values = read_channels<std::uint8_t>(name, image, OIIO::TypeDesc::UINT8);
  return {image.width, image.height,
          expand_to_rgba<std::uint8_t>(values, pixel_count(image.width, image.height), image.channels, 255)};
}

RgbaFloatImage read_rgba_float(const std::filesystem::path& path) {
  OpenedImage image = open_image(path);
  const std::vector<float> values = read_channels<float>(path, image, OIIO::TypeDesc::FLOAT);
  return {image.width, image.height,
          expand_to_rgba<float>(values, pixel_count(image.width, image.height), image.channels, 1.0f)};
}

constexpr ImageCodec codec{encode, read_rgba8, decode_rgba8, read_rgba_float};

}  // namespace
}  // namespace sks::gfx

extern "C" __attribute__((visibility("default"))) const sks::gfx::ImageCodec* sketchstage_image_codec() { return &sks::gfx::codec; }

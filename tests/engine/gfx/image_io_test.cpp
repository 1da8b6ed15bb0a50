#include "engine/gfx/image_io.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "tests/support/full_disk.hpp"

namespace sks::gfx {
namespace {

namespace fs = std::filesystem;

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = fs::temp_directory_path() / ("sks_image_io_" + test + "_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::vector<fs::path> folder_contents() const {
    std::vector<fs::path> names;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder_)) names.push_back(entry.path().filename());
    return names;
  }

  fs::path folder_;
};

std::vector<std::uint8_t> gradient_rgba8(int width, int height) {
  std::vector<std::uint8_t> pixels;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      pixels.push_back(static_cast<std::uint8_t>(x * 255 / (width - 1)));
      pixels.push_back(static_cast<std::uint8_t>(y * 255 / (height - 1)));
      pixels.push_back(static_cast<std::uint8_t>((x * 31 + y * 17) % 256));
      pixels.push_back(static_cast<std::uint8_t>(255 - (x + y) % 200));
    }
  return pixels;
}

std::vector<char> file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expect_error_naming(const std::function<void()>& action, const std::string& name) {
  try {
    action();
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
  }
}

bool open_image_io_mapped() {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find("libOpenImageIO") != std::string::npos) return true;
  return false;
}

// OpenImageIO (and the 260 libraries it brings) is loaded with the first image, not at start:
// commands that read no image start without it.
TEST_F(ImageIo, OpenImageIoIsLoadedWithTheFirstImage) {
  if (open_image_io_mapped()) GTEST_SKIP() << "an earlier case of this process read an image (ctest runs each case alone)";
  const fs::path path = folder_ / "first.png";
  write_png(path, 7, 5, gradient_rgba8(7, 5));
  EXPECT_TRUE(open_image_io_mapped());
  EXPECT_EQ(read_image_rgba8(path).width, 7);
}

TEST_F(ImageIo, ACodecThatDoesNotLoadIsPassedOverForTheNextPlace) {
  if (open_image_io_mapped()) GTEST_SKIP() << "an earlier case of this process loaded the codec (ctest runs each case alone)";
  ::setenv("SKETCHSTAGE_IMAGE_CODEC", (folder_ / "no_codec.so").c_str(), 1);
  std::ofstream(folder_ / "no_codec.so") << "not a shared object";
  const fs::path path = folder_ / "refused.png";
  // The build's own module is found after the named one fails to load.
  write_png(path, 7, 5, gradient_rgba8(7, 5));
  ::unsetenv("SKETCHSTAGE_IMAGE_CODEC");
  EXPECT_TRUE(fs::exists(path));
}

TEST_F(ImageIo, PngRoundTripsExactly) {
  const std::vector<std::uint8_t> pixels = gradient_rgba8(7, 5);
  const fs::path path = folder_ / "gradient.png";
  write_png(path, 7, 5, pixels);
  const Rgba8Image image = read_image_rgba8(path);
  EXPECT_EQ(image.width, 7);
  EXPECT_EQ(image.height, 5);
  EXPECT_EQ(image.pixels, pixels);
  EXPECT_EQ(folder_contents(), std::vector<fs::path>{"gradient.png"});
}

TEST_F(ImageIo, RowZeroIsTheTopOfTheFile) {
  std::vector<std::uint8_t> pixels(2 * 2 * 4, 0);
  pixels[0] = 255;  // top-left red
  pixels[3] = 255;
  for (int i = 4; i < 16; ++i) pixels[static_cast<std::size_t>(i)] = (i % 4 == 3) ? 255 : 0;
  const fs::path path = folder_ / "corner.png";
  write_png(path, 2, 2, pixels);
  const Rgba8Image image = read_image_rgba8(path);
  EXPECT_EQ(image.pixel(0, 0)[0], 255);
  EXPECT_EQ(image.pixel(0, 1)[0], 0);
}

TEST_F(ImageIo, ExrRoundTripsFloats) {
  std::vector<float> pixels;
  for (int i = 0; i < 3 * 2; ++i) {
    pixels.push_back(0.125f * static_cast<float>(i));
    pixels.push_back(-1.5f + static_cast<float>(i));
    pixels.push_back(1000.25f);
    pixels.push_back(i % 2 == 0 ? 1.0f : 0.5f);
  }
  const fs::path path = folder_ / "values.exr";
  write_exr(path, 3, 2, pixels);
  const RgbaFloatImage image = read_image_rgba_float(path);
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.pixels, pixels);
}

TEST_F(ImageIo, GreyImagesReadAsOpaqueRgba) {
  const fs::path path = folder_ / "grey.pgm";
  {
    std::ofstream out(path, std::ios::binary);
    out << "P5\n2 1\n255\n";
    out.put(static_cast<char>(10)).put(static_cast<char>(200));
  }
  const Rgba8Image image = read_image_rgba8(path);
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 1);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{10, 10, 10, 255, 200, 200, 200, 255}));
}

TEST_F(ImageIo, MissingFolderThrowsNamingThePathAndLeavesNothing) {
  const fs::path path = folder_ / "no_such_folder" / "frame.png";
  const std::vector<std::uint8_t> pixels = gradient_rgba8(4, 4);
  expect_error_naming([&] { write_png(path, 4, 4, pixels); }, path.string());
  EXPECT_FALSE(fs::exists(path.parent_path()));
  EXPECT_TRUE(folder_contents().empty());
}

TEST_F(ImageIo, BadPixelDataKeepsTheGoodFile) {
  const fs::path path = folder_ / "frame.png";
  write_png(path, 4, 4, gradient_rgba8(4, 4));
  const std::vector<char> good = file_bytes(path);
  const std::vector<std::uint8_t> short_data(10, 0);
  expect_error_naming([&] { write_png(path, 4, 4, short_data); }, path.string());
  expect_error_naming([&] { write_png(path, 0, 4, {}); }, path.string());
  EXPECT_EQ(file_bytes(path), good);
  EXPECT_EQ(folder_contents(), std::vector<fs::path>{"frame.png"});
}

// The write itself succeeds here and only the final rename fails: the temporary must go too.
TEST_F(ImageIo, FailedRenameLeavesNoTemporaryBehind) {
  const fs::path target = folder_ / "taken.png";
  fs::create_directories(target / "child");  // a non-empty folder cannot be replaced by a file
  expect_error_naming([&] { write_png(target, 4, 4, gradient_rgba8(4, 4)); }, target.string());
  EXPECT_TRUE(fs::is_directory(target / "child"));
  EXPECT_EQ(folder_contents(), std::vector<fs::path>{"taken.png"});
}

TEST_F(ImageIo, AWriteThatFillsTheDiskKeepsTheGoodFile) {
  const fs::path path = folder_ / "frame.png";
  write_png(path, 4, 4, gradient_rgba8(4, 4));
  const std::vector<char> good = file_bytes(path);
  // Noise: no compression brings it under the limit.
  std::vector<std::uint8_t> noise(512 * 512 * 4);
  std::uint32_t state = 12345;
  for (std::uint8_t& b : noise) b = static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
  std::vector<float> linear(noise.begin(), noise.end());
  {
    const test::FullDisk full(4096);
    expect_error_naming([&] { write_png(path, 512, 512, noise); }, path.string());
    expect_error_naming([&] { write_exr(folder_ / "frame.exr", 512, 512, linear); }, "frame.exr");
  }
  EXPECT_EQ(file_bytes(path), good);
  EXPECT_EQ(folder_contents(), std::vector<fs::path>{"frame.png"}) << "no temporary, no half EXR";
}

TEST_F(ImageIo, ReadingAMissingFileNamesIt) {
  const fs::path path = folder_ / "absent.png";
  expect_error_naming([&] { (void)read_image_rgba8(path); }, path.string());
  expect_error_naming([&] { (void)read_image_rgba8(path); }, "no such file");
}

TEST_F(ImageIo, ReadingAFileThatIsNoImageNamesIt) {
  const fs::path path = folder_ / "notes.png";
  std::ofstream(path) << "this is not a PNG";
  expect_error_naming([&] { (void)read_image_rgba8(path); }, path.string());
  expect_error_naming([&] { (void)read_image_rgba8(folder_); }, "is not a regular file");
}

TEST_F(ImageIo, DecodesAnImageFromMemory) {
  const std::vector<std::uint8_t> pixels = gradient_rgba8(9, 4);
  const fs::path path = folder_ / "gradient.png";
  write_png(path, 9, 4, pixels);
  const std::vector<char> bytes = file_bytes(path);
  const Rgba8Image image =
      decode_image_rgba8(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), "scene.gltf /images/0");
  EXPECT_EQ(image.width, 9);
  EXPECT_EQ(image.height, 4);
  EXPECT_EQ(image.pixels, pixels) << "straight alpha, as stored";
}

TEST_F(ImageIo, DecodingBytesThatAreNoImageNamesThem) {
  const std::vector<std::uint8_t> text = {'h', 'e', 'l', 'l', 'o'};
  expect_error_naming([&] { decode_image_rgba8(text, "scene.gltf /images/3 (wall.png)"); }, "scene.gltf /images/3 (wall.png): not an image format");
  // A PNG whose header chunk is damaged (its checksum is wrong). A file cut short fails as well,
  // but OpenImageIO 2.4 leaks a string on that path, which the sanitizer build would report.
  const std::vector<std::uint8_t> damaged = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                             0, 0, 0, 2, 0, 0, 0, 2, 8, 6, 0, 0, 0, 0xde, 0xad, 0xbe, 0xef,
                                             0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  expect_error_naming([&] { decode_image_rgba8(damaged, "scene.gltf /images/4"); }, "scene.gltf /images/4: cannot decode the image");
}

}  // namespace
}  // namespace sks::gfx

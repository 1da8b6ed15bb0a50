#include "engine/gltf/glb_container.hpp"

#include <gtest/gtest.h>

#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {
namespace {

std::vector<std::uint8_t> sample() {
  const std::vector<std::uint8_t> bin_chunk = {4, 0, 0, 0, 'B', 'I', 'N', 0, 1, 2, 3, 4};
  return join_glb("{\"asset\":{}}", bin_chunk);
}

std::string error_of(const std::vector<std::uint8_t>& bytes) {
  try {
    split_glb(bytes, "s.glb");
  } catch (const GltfError& e) {
    return e.what();
  }
  return "";
}

TEST(GlbContainer, SplitsWhatItJoins) {
  const std::vector<std::uint8_t> bytes = sample();
  ASSERT_TRUE(looks_like_glb(bytes));
  const GlbParts parts = split_glb(bytes, "s.glb");
  EXPECT_EQ(parts.json, "{\"asset\":{}}");  // 12 bytes: no padding needed
  ASSERT_EQ(parts.bin.size(), 4u);
  EXPECT_EQ(parts.bin[3], 4);
  EXPECT_EQ(join_glb(parts.json, parts.after_json), bytes);
}

TEST(GlbContainer, IgnoresBytesPastTheStatedLength) {
  std::vector<std::uint8_t> bytes = sample();
  bytes.push_back(0);
  const GlbParts parts = split_glb(bytes, "s.glb");
  EXPECT_EQ(parts.ignored_after, 1u);
  EXPECT_EQ(parts.bin.size(), 4u);
}

TEST(GlbContainer, NamesTheByteOfEachFault) {
  std::vector<std::uint8_t> bytes = sample();
  bytes[4] = 1;
  EXPECT_EQ(error_of(bytes), "s.glb: byte 4: GLB version 1, only 2 is read");
  bytes = sample();
  bytes.pop_back();
  EXPECT_EQ(error_of(bytes), "s.glb: byte 8: the header says 44 bytes, the file has 43");
  bytes = sample();
  bytes[12] = 200;
  EXPECT_EQ(error_of(bytes), "s.glb: byte 12: chunk of 200 bytes runs past the end of the file");
  bytes = sample();
  bytes[12] = 10;  // 10 is inside the file but not 4-aligned
  EXPECT_EQ(error_of(bytes), "s.glb: byte 12: chunk length 10 is not a multiple of 4");
  bytes = sample();
  bytes.resize(bytes.size() - 2);
  bytes[8] = static_cast<std::uint8_t>(bytes.size());
  EXPECT_NE(error_of(bytes).find("byte 32: chunk of 4 bytes runs past"), std::string::npos);
  EXPECT_EQ(error_of({'g', 'l', 'T', 'F'}), "s.glb: byte 0: shorter than the 12-byte GLB header");
}

TEST(GlbContainer, RefusesASecondBinChunk) {
  std::vector<std::uint8_t> chunks = {4, 0, 0, 0, 'B', 'I', 'N', 0, 1, 2, 3, 4, 4, 0, 0, 0, 'B', 'I', 'N', 0, 1, 2, 3, 4};
  EXPECT_EQ(error_of(join_glb("{\"asset\":{}}", chunks)), "s.glb: byte 48: a second BIN chunk");
}

}  // namespace
}  // namespace sks::gltf

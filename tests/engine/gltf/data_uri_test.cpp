#include "engine/gltf/data_uri.hpp"

#include <gtest/gtest.h>

namespace sks::gltf {
namespace {

std::string why_of(const std::string& uri) {
  std::string why;
  EXPECT_FALSE(decode_data_uri(uri, why)) << uri;
  return why;
}

TEST(DataUri, DecodesBase64WithItsPadding) {
  std::string why;
  for (const auto& [uri, bytes] : std::vector<std::pair<std::string, std::vector<std::uint8_t>>>{
           {"data:application/octet-stream;base64,AAECAw==", {0, 1, 2, 3}},
           {"data:application/octet-stream;base64,AAEC", {0, 1, 2}},
           {"data:application/gltf-buffer;base64,/w==", {255}},
           {"data:application/octet-stream;base64,", {}}}) {
    const auto data = decode_data_uri(uri, why);
    ASSERT_TRUE(data) << uri << ": " << why;
    EXPECT_EQ(data->bytes, bytes) << uri;
  }
  EXPECT_EQ(decode_data_uri("data:IMAGE/PNG;base64,AA==", why)->media_type, "image/png");
}

TEST(DataUri, DecodesPercentEncodedData) {
  std::string why;
  const auto data = decode_data_uri("data:application/gltf-buffer,0%41%ff", why);
  ASSERT_TRUE(data) << why;
  EXPECT_EQ(data->bytes, (std::vector<std::uint8_t>{'0', 'A', 0xFF}));
}

TEST(DataUri, NamesWhatIsMalformed) {
  EXPECT_EQ(why_of("data:"), "a data: URI needs a comma before its data");
  EXPECT_EQ(why_of("data:application/octet-stream;;base64,AA=="), "'' is not a parameter (name=value) of the media type");
  EXPECT_EQ(why_of("data:application/octet-stream;base64,AAA"), "its base64 data is 3 characters, not a multiple of 4");
  EXPECT_EQ(why_of("data:application/octet-stream;base64,A=AA"), "character 38 is not base64");
  EXPECT_EQ(why_of("data:application/octet-stream;base64,AA*A"), "character 39 is not base64");
  EXPECT_EQ(why_of("data:text;base64,AA=="), "'text' is not a media type");
  EXPECT_EQ(why_of("data:application/gltf-buffer,%4"), "malformed percent escape at character 29");
}

}  // namespace
}  // namespace sks::gltf

#include "game/file_kind.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace sks::game {
namespace {

std::string kind_of(const std::string& text) {
  const std::vector<std::uint8_t> bytes(text.begin(), text.end());
  return other_file_kind(bytes);
}

TEST(FileKind, ScenesImagesAndDocumentsAreNamedForWhatTheyAre) {
  EXPECT_EQ(kind_of(std::string("glTF\x02\x00\x00\x00", 8)), "a GLB scene (open it with sketchstage present)");
  EXPECT_EQ(kind_of("\x89PNG\r\n\x1a\n"), "a PNG image");
  EXPECT_EQ(kind_of("{\n  \"asset\": {\"version\": \"2.0\"}, \"skins\": [{\"skeleton\": 0}]}"),
            "a glTF scene (open it with sketchstage present)");
  EXPECT_EQ(kind_of("{\"skeleton\": {\"nodes\": []}}"), "a contour document (open it with sketchstage studio)");
  EXPECT_EQ(kind_of("{\"format\":\"sketchstage-gestures\"}"), "a gesture set (use it with sketchstage gestures classify)");
  EXPECT_EQ(kind_of("  {\"x\": 1}"), "a JSON file");
}

TEST(FileKind, ScriptsAndTextAreNoneOfThem) {
  EXPECT_EQ(kind_of("at 1 pen down 10 10\n"), "");
  EXPECT_EQ(kind_of(""), "");
  EXPECT_EQ(kind_of("# a comment {\n"), "");
}

}  // namespace
}  // namespace sks::game

#include "engine/gltf/confined_files.hpp"

#include <gtest/gtest.h>

#include "engine/gltf/gltf_error.hpp"

namespace sks::gltf {
namespace {

TEST(ConfinedFiles, AcceptsRelativePathsAndDataUris) {
  EXPECT_NO_THROW(check_uri("scene.bin", "s.gltf", "/buffers/0/uri"));
  EXPECT_NO_THROW(check_uri("sub/dir/scene%20one.bin", "s.gltf", "/buffers/0/uri"));
  EXPECT_NO_THROW(check_uri("data:application/octet-stream;base64,AAAA", "s.gltf", "/buffers/0/uri"));
  EXPECT_EQ(percent_decoded("a%20b%2Fc"), "a b/c");
}

TEST(ConfinedFiles, RefusesEverythingElse) {
  for (const char* uri : {"/etc/passwd", "../x.bin", "a/../../x.bin", "%2E%2E/x.bin", "https://example.com/x.bin", "file:x.bin",
                          "C:\\x.bin", "a\\b.bin", "", "%zz", "x%0"})
    EXPECT_THROW(check_uri(uri, "s.gltf", "/buffers/0/uri"), GltfError) << uri;
  try {
    check_uri("../x.bin", "s.gltf", "/buffers/2/uri");
  } catch (const GltfError& e) {
    EXPECT_STREQ(e.what(), "s.gltf: /buffers/2/uri: '../x.bin' leaves the file's folder (..)");
  }
}

TEST(ConfinedFiles, NamesAWindowsPathAsOne) {
  try {
    check_uri("C:\\Users\\me\\tex.png", "s.gltf", "/images/0/uri");
    ADD_FAILURE() << "accepted";
  } catch (const GltfError& e) {
    EXPECT_STREQ(e.what(), "s.gltf: /images/0/uri: 'C:\\Users\\me\\tex.png' is an absolute Windows path; only paths relative to the file are read");
  }
}

TEST(ConfinedFiles, NothingOutsideTheFolderLiesInside) {
  const std::filesystem::path folder = std::filesystem::canonical(std::filesystem::temp_directory_path());
  EXPECT_FALSE(lies_inside(folder, "/etc/hostname"));
  EXPECT_FALSE(lies_inside(folder, (folder / ".." / "x").string()));
  EXPECT_TRUE(lies_inside(folder, (folder / "x.bin").string()));
  EXPECT_FALSE(lies_inside({}, (folder / "x.bin").string()));
}

}  // namespace
}  // namespace sks::gltf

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

TEST(ConfinedFiles, CallbacksReadNothingOutsideTheFolder) {
  ConfinedFolder folder;
  folder.folder = std::filesystem::temp_directory_path();
  const tinygltf::FsCallbacks fs = confined_callbacks(folder);
  std::vector<unsigned char> bytes;
  std::string err;
  EXPECT_FALSE(fs.ReadWholeFile(&bytes, &err, "/etc/hostname", fs.user_data));
  EXPECT_FALSE(fs.FileExists("/etc/hostname", fs.user_data));
  EXPECT_EQ(fs.ExpandFilePath("~/$HOME", fs.user_data), "~/$HOME");
  const ConfinedFolder none;
  const tinygltf::FsCallbacks nothing = confined_callbacks(none);
  EXPECT_FALSE(nothing.FileExists((folder.folder / "x").string(), nothing.user_data));
}

}  // namespace
}  // namespace sks::gltf

#pragma once
// The real HID recordings in ../shared/data/hid/devices, when that folder is there: the tests that
// read them skip with a message otherwise.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace sks::test {

inline std::filesystem::path hid_corpus_dir() { return std::filesystem::path(SKETCHSTAGE_SHARED_DATA_DIR) / "hid" / "devices"; }

// Every .hid file in the corpus, sorted by name; empty when the folder is absent.
inline std::vector<std::filesystem::path> hid_corpus_files() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = hid_corpus_dir();
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".hid") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace sks::test

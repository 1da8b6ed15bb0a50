#include "game/studio/studio_start.hpp"

#include <stdexcept>
#include <string_view>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/content_hash.hpp"
#include "engine/core/hex.hpp"
#include "game/recording.hpp"
#include "game/studio/studio_session.hpp"
#include "systems/studio/contour_document.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::game {

std::filesystem::path start_document_path(const std::filesystem::path& journal_path) {
  std::filesystem::path copy = journal_path;
  copy += ".start.json";
  return copy;
}

journal::JournalHeader make_studio_header(const std::string& source, const std::filesystem::path& journal_path,
                                          const std::optional<Skeleton>& opened) {
  journal::JournalHeader header = make_journal_header(source, 0, studio_mode);
  if (!opened) return header;
  const std::string text = contour::document_to_json({*opened, {}});
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  const std::filesystem::path copy = start_document_path(journal_path);
  write_file_atomically(copy, bytes);
  header.scene = copy.filename().string();  // beside the journal: the two move together
  header.scene_hash = content_hash(bytes);
  return header;
}

Skeleton studio_start_skeleton(const journal::JournalHeader& header, const std::filesystem::path& journal_path) {
  if (header.scene.empty()) return contour::initial_skeleton();
  const std::filesystem::path copy = journal_path.parent_path() / header.scene;
  if (!std::filesystem::exists(copy))
    throw std::runtime_error(journal_path.string() + ": the document it starts from, " + copy.string() + ", is missing");
  const std::vector<std::uint8_t> bytes = read_whole_file(copy);
  if (content_hash(bytes) != header.scene_hash)
    throw std::runtime_error(journal_path.string() + ": the document it starts from, " + copy.string() +
                             ", has changed since the session was recorded (hash " + hex64(content_hash(bytes)) +
                             ", recorded " + hex64(header.scene_hash) + ")");
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return contour::parse_document(text, copy.string()).skeleton;
}

}  // namespace sks::game

#pragma once
// The document a studio session starts from travels with its journal. Before the first tick a
// copy of it is written beside the journal (FILE.ssrec.start.json), and the header names the copy
// and its content hash. The user's own document can then be saved over, moved or deleted and the
// journal still replays; a copy that was changed is refused by name.

#include <filesystem>
#include <optional>
#include <string>

#include "components/skeleton.hpp"
#include "engine/journal/journal_format.hpp"

namespace sks::game {

// The header of a studio journal at `journal_path`; writes the copy when the session starts from
// an opened document (`opened`), and names none for a new one (the initial oval).
journal::JournalHeader make_studio_header(const std::string& source, const std::filesystem::path& journal_path,
                                          const std::optional<Skeleton>& opened);

// The skeleton a studio journal starts from. Throws std::runtime_error naming the journal and
// the copy when the copy is missing, changed or malformed.
Skeleton studio_start_skeleton(const journal::JournalHeader& header, const std::filesystem::path& journal_path);

// Where make_studio_header puts the copy.
std::filesystem::path start_document_path(const std::filesystem::path& journal_path);

}  // namespace sks::game

#pragma once
// What `sketchstage --version` says: the release and the sources it was built from.
#include <string>

namespace sks::game {

// "git 745c7f6a1b2c", with " with uncommitted changes" where the tree differed from it, or "not
// from a git checkout"; written at build time (tools/cmake/write_git_revision.cmake).
extern const char* const source_revision;

inline std::string version_line() { return std::string("sketchstage ") + SKETCHSTAGE_VERSION + " (" + source_revision + ")"; }

}  // namespace sks::game

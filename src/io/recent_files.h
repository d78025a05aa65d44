// The File > Open Recent list, kept between sessions: newest first, at most kMaxRecentFiles
// absolute paths, in $XDG_STATE_HOME/curvedit/recent.json as {"recent": ["/a/b.json", ...]}.
// The list is a convenience, so a missing file is an empty list and a broken one is reported
// (one line naming the file and the problem) and then treated as empty.
#pragma once
#include "core/result.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace curvedit::io {

inline constexpr std::size_t kMaxRecentFiles = 8;

/// stateDirectory() / "recent.json".
std::filesystem::path recentFilesPath();

/// The list in `file`: empty if there is no such file; an error if it is not the format above.
/// Entries past kMaxRecentFiles are dropped.
core::Result<std::vector<std::string>> readRecentFiles(const std::filesystem::path& file);

/// Replaces `file` by the list atomically (writeFileAtomically), creating its folder (0700,
/// as the recovery files: the names of a user's documents are private).
core::Status writeRecentFiles(const std::filesystem::path& file, const std::vector<std::string>& paths);

}  // namespace curvedit::io

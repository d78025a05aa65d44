// Whole-file reading with a size limit, and atomic replacement of a file (temp, fsync, rename).
// Both report failures as one-line messages that name the file and the reason (strerror).
#pragma once
#include "core/result.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace curvedit::io {

/// Reads a regular file whole. Refuses directories, devices and FIFOs (opened non-blocking so a
/// FIFO cannot hang us) and files larger than maxBytes, before reading them.
/// Messages: "<path>: is a directory", "<path>: 300 MiB is over the limit of 256 MiB", ...
core::Result<std::string> readFileLimited(const std::filesystem::path& path, std::uintmax_t maxBytes);

/// Replaces path by content so that, whatever happens (crash, SIGKILL, power loss on a journaled
/// file system), path holds either its old content or the new one, never a mix:
/// a temp file in the same folder (rename is only atomic within one file system) is written,
/// fsync'ed, given the old file's permissions, renamed over path, then the folder is fsync'ed so
/// the rename itself is durable. A symbolic link at path is followed: its target is replaced.
/// On failure the temp file is removed, path is untouched and the message says why, e.g.
/// "cannot save /a/b.json: No space left on device (writing /a/.b.json.tmp-3f9c2a); the old file is unchanged".
core::Status writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Makes sure the folder that will hold `file` exists: if missing it is created with its parents,
/// readable by the owner only (0700: state files name a user's documents). A failure says
/// "creating <folder>: <reason>", for the caller to put after what it could not write.
core::Status ensurePrivateFolderFor(const std::filesystem::path& file);

/// "12 bytes", "3.5 MiB": sizes in messages.
std::string formatSize(std::uintmax_t bytes);

}  // namespace curvedit::io

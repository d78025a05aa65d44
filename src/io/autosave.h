// Recovery files for autosave: where they live, writing them atomically, finding them after a
// crash. The model decides when to autosave; this file only knows how and where.
//
// A recovery file is an ordinary curvedit document (it opens as one) with one more top-level
// key, "curveditRecovery": {"document": "/abs/path.json" or null, "savedAt": unix seconds}.
// It lives next to its document as ".<file name>.recovery", or, for untitled documents and
// folders we may not write to, in $XDG_STATE_HOME/curvedit (default ~/.local/state/curvedit).
#pragma once
#include "core/result.h"
#include "model/document.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace curvedit::io {

/// $XDG_STATE_HOME/curvedit if that is an absolute path, else $HOME/.local/state/curvedit.
std::filesystem::path stateDirectory();

/// The recovery file of a document: next to it if its folder is writable, else in the state
/// directory under a name made unique by a hash of the document's absolute path.
std::filesystem::path recoveryPathFor(const std::filesystem::path& document);

/// A fresh recovery file name for an untitled document of this process, in the state directory.
std::filesystem::path untitledRecoveryPath();

/// Writes the document with its recovery metadata atomically (temp, fsync, rename) to
/// recoveryPath, creating the state directory if needed (mode 0700: documents are private).
/// stoppedBy: the signal that is ending the editor ("SIGTERM"), for the next start to say why
/// the changes were left (the metadata's "stoppedBy"); none for an autosave.
core::Status writeRecovery(const model::Document& doc, const std::optional<std::filesystem::path>& document,
                           const std::filesystem::path& recoveryPath,
                           const std::optional<std::string>& stoppedBy = std::nullopt);

struct RecoveryFile {
    std::filesystem::path path;                     ///< the recovery file itself
    std::optional<std::filesystem::path> document;  ///< what it recovers; none for untitled
    std::int64_t savedAt = 0;                       ///< unix seconds, as written
    /// The signal the editor was stopped by, when it wrote this file on its way out; none when
    /// the file is an autosave the editor left by crashing (or being killed outright).
    std::optional<std::string> stoppedBy;
};

/// Loads a recovery file as the document it holds (the metadata key removed), validated like
/// any document; also gives its metadata.
core::Result<model::Document> readRecovery(const std::filesystem::path& recoveryPath, RecoveryFile* info = nullptr);

/// The recovery file left for this document (in either place), if any.
std::optional<RecoveryFile> findRecovery(const std::filesystem::path& document);

/// Recovery files of untitled documents in the state directory, newest first.
std::vector<RecoveryFile> findUntitledRecoveries();

/// When a recovery file was written, as local time "2026-12-13 22:31:05" ("an unknown time" when
/// the file did not say).
std::string savedAtText(std::int64_t unixSeconds);

/// One line for logs and the terminal: which document has unsaved changes from when, and where
/// they are kept ("unsaved changes to /a/b.json from 2026-12-13 22:31:05 in /a/.b.json.recovery").
std::string describeRecovery(const RecoveryFile& recovery);

/// Deletes a recovery file (after a successful save, or when the user declines it); a missing
/// file is fine.
core::Status removeRecovery(const std::filesystem::path& recoveryPath);

}  // namespace curvedit::io

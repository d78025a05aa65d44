// The small JSON files curvedit keeps between sessions in its state folder (the recent files,
// the view): read whole, size-limited, a missing file being no error. Not for documents, which
// keep what they do not know as written (json_format.h).
#pragma once
#include "core/result.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>

namespace curvedit::io {

/// The JSON value in `file`; nullopt when there is no such file; an error naming the file when
/// it cannot be read, is larger than maxBytes or is not JSON.
core::Result<std::optional<nlohmann::json>> readStateFile(const std::filesystem::path& file, std::uintmax_t maxBytes);

}  // namespace curvedit::io

// How the editor's window was laid out when it last closed, kept between sessions: which
// panels and overlays were shown and how wide the inspector was dragged, in
// $XDG_STATE_HOME/curvedit/view.json as {"view": {"controlPolygon": true, ...}}. Like the
// recent-files list a convenience: a missing file or key leaves the default, a broken file is
// reported (one line naming the file and the problem) and then left as if missing.
#pragma once
#include "core/result.h"

#include <filesystem>
#include <optional>

namespace curvedit::io {

/// Each field as stored; unset: the editor's default.
struct ViewPreferences {
    std::optional<bool> controlPolygon, hull, basisPanel, inspector, grid, tessellation;
    /// The dragged inspector width in ImGui units at scale 1, finite and >= 0 (0: the default).
    std::optional<double> inspectorWidth;
    bool operator==(const ViewPreferences&) const = default;
};

/// stateDirectory() / "view.json".
std::filesystem::path viewPreferencesPath();

/// The preferences in `file`: all unset if there is no such file; an error naming the file and
/// the key if it is not the format above (a key of the wrong type, a bad width). Unknown keys
/// are ignored, so that a later version's file still opens.
core::Result<ViewPreferences> readViewPreferences(const std::filesystem::path& file);

/// Replaces `file` by the set fields atomically, creating its folder.
core::Status writeViewPreferences(const std::filesystem::path& file, const ViewPreferences& prefs);

}  // namespace curvedit::io

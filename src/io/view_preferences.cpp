// The view preferences on disk (see view_preferences.h).
#include "io/view_preferences.h"

#include "io/autosave.h"
#include "io/file_io.h"
#include "io/state_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <utility>

namespace curvedit::io {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr std::uintmax_t kMaxBytes = 1 << 16;  // a dozen keys; anything far bigger is not ours

// The switches, by their key: one table for reading and writing.
constexpr std::pair<const char*, std::optional<bool> ViewPreferences::*> kSwitches[] = {
    {"controlPolygon", &ViewPreferences::controlPolygon}, {"hull", &ViewPreferences::hull},
    {"basisPanel", &ViewPreferences::basisPanel},         {"inspector", &ViewPreferences::inspector},
    {"grid", &ViewPreferences::grid},                     {"tessellation", &ViewPreferences::tessellation},
};
constexpr const char* kWidthKey = "inspectorWidth";

}  // namespace

fs::path viewPreferencesPath() { return stateDirectory() / "view.json"; }

core::Result<ViewPreferences> readViewPreferences(const fs::path& file) {
    auto read = readStateFile(file, kMaxBytes);
    if (!read) return read.error();
    if (!*read) return ViewPreferences{};
    const json& doc = **read;
    if (!doc.is_object() || !doc.contains("view") || !doc["view"].is_object())
        return core::makeError(file.string() + ": expected {\"view\": {...}}");
    const json& view = doc["view"];
    ViewPreferences out;
    for (const auto& [key, field] : kSwitches) {
        if (!view.contains(key)) continue;
        if (!view[key].is_boolean()) return core::makeError(file.string() + ": view." + key + " is not true or false");
        out.*field = view[key].get<bool>();
    }
    if (view.contains(kWidthKey)) {
        const json& w = view[kWidthKey];
        if (!w.is_number() || !std::isfinite(w.get<double>()) || w.get<double>() < 0.0)
            return core::makeError(file.string() + ": view." + kWidthKey + " is not a width (a number >= 0)");
        out.inspectorWidth = w.get<double>();
    }
    return out;
}

core::Status writeViewPreferences(const fs::path& file, const ViewPreferences& prefs) {
    if (auto folder = ensurePrivateFolderFor(file); !folder)
        return core::makeError("cannot write " + file.string() + ": " + folder.error().message);
    json view = json::object();
    for (const auto& [key, field] : kSwitches)
        if (prefs.*field) view[key] = *(prefs.*field);
    if (prefs.inspectorWidth && std::isfinite(*prefs.inspectorWidth)) view[kWidthKey] = *prefs.inspectorWidth;
    return writeFileAtomically(file, json{{"view", view}}.dump(2) + "\n");
}

}  // namespace curvedit::io

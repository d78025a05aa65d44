// The recent-files list on disk (see recent_files.h).
#include "io/recent_files.h"

#include "io/autosave.h"
#include "io/file_io.h"
#include "io/state_file.h"

#include <nlohmann/json.hpp>


namespace curvedit::io {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A list of eight paths is a few kilobytes; anything far bigger is not ours.
constexpr std::uintmax_t kMaxBytes = 1 << 20;

}  // namespace

fs::path recentFilesPath() { return stateDirectory() / "recent.json"; }

core::Result<std::vector<std::string>> readRecentFiles(const fs::path& file) {
    auto read = readStateFile(file, kMaxBytes);
    if (!read) return read.error();
    if (!*read) return std::vector<std::string>{};
    const json& doc = **read;
    if (!doc.is_object() || !doc.contains("recent") || !doc["recent"].is_array())
        return core::makeError(file.string() + ": expected {\"recent\": [paths]}");
    std::vector<std::string> out;
    const json& list = doc["recent"];
    for (std::size_t i = 0; i < list.size() && out.size() < kMaxRecentFiles; ++i) {
        if (!list[i].is_string() || list[i].get<std::string>().empty())
            return core::makeError(file.string() + ": recent[" + std::to_string(i) + "] is not a path");
        out.push_back(list[i].get<std::string>());
    }
    return out;
}

core::Status writeRecentFiles(const fs::path& file, const std::vector<std::string>& paths) {
    if (auto folder = ensurePrivateFolderFor(file); !folder)
        return core::makeError("cannot write " + file.string() + ": " + folder.error().message);
    json doc = {{"recent", json::array()}};
    for (std::size_t i = 0; i < paths.size() && i < kMaxRecentFiles; ++i) doc["recent"].push_back(paths[i]);
    return writeFileAtomically(file, doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
}

}  // namespace curvedit::io

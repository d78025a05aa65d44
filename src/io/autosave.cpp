// Recovery files: locations, the metadata key, atomic writing through the document writer.
#include "io/autosave.h"

#include "io/file_io.h"
#include "io/json_format.h"
#include "io/json_members.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <unistd.h>

namespace curvedit::io {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr const char* kMetaKey = "curveditRecovery";
constexpr const char* kSuffix = ".recovery";

/// FNV-1a, 64 bits: a stable short name for a path (not security relevant).
std::string hashName(const std::string& s) {
    std::uint64_t h = 14695981039346656037ull;
    for (const unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    char buffer[20];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
    return buffer;
}

fs::path absoluteOf(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? p : a;
}

fs::path besideDocument(const fs::path& absolute) {
    return absolute.parent_path() / ("." + absolute.filename().string() + kSuffix);
}

fs::path inStateDirectory(const fs::path& absolute) {
    return stateDirectory() / (hashName(absolute.string()) + "-" + absolute.filename().string() + kSuffix);
}

std::optional<RecoveryFile> infoOf(const fs::path& recovery) {
    RecoveryFile info;
    if (!readRecovery(recovery, &info).ok()) return std::nullopt;
    return info;
}

}  // namespace

fs::path stateDirectory() {
    if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "curvedit";
    const char* home = std::getenv("HOME");
    return fs::path(home && *home ? home : "/tmp") / ".local" / "state" / "curvedit";
}

fs::path recoveryPathFor(const fs::path& document) {
    const fs::path absolute = absoluteOf(document);
    // Beside the document when we may create files there: found by whoever opens the document,
    // on whatever machine; else in our own state directory.
    if (::access(absolute.parent_path().c_str(), W_OK) == 0) return besideDocument(absolute);
    return inStateDirectory(absolute);
}

fs::path untitledRecoveryPath() {
    static std::atomic<unsigned> counter{0};
    const auto now = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    return stateDirectory() / ("untitled-" + std::to_string(now) + "-" + std::to_string(::getpid()) + "-" +
                               std::to_string(counter.fetch_add(1)) + kSuffix);
}

core::Status writeRecovery(const model::Document& doc, const std::optional<fs::path>& document, const fs::path& recoveryPath,
                           const std::optional<std::string>& stoppedBy) {
    model::Document copy = doc;
    if (!copy.extraJson.empty() && !json::parse(copy.extraJson, nullptr, false).is_object())
        return core::makeError("cannot write recovery file " + recoveryPath.string() + ": the document's extra JSON is not an object");
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    json meta = {{"document", document ? json(absoluteOf(*document).string()) : json(nullptr)}, {"savedAt", seconds}};
    if (stoppedBy) meta["stoppedBy"] = *stoppedBy;
    // The document's own unknown keys go through as written, beside the meta key.
    copy.extraJson = withMember(copy.extraJson, kMetaKey, meta.dump(-1, ' ', false, json::error_handler_t::replace));
    if (auto folder = ensurePrivateFolderFor(recoveryPath); !folder)
        return core::makeError("cannot write recovery file " + recoveryPath.string() + ": " + folder.error().message);
    return saveDocument(copy, recoveryPath);
}

core::Result<model::Document> readRecovery(const fs::path& recoveryPath, RecoveryFile* info) {
    auto doc = loadDocument(recoveryPath);
    if (!doc.ok()) return doc.error();
    json extra = doc->extraJson.empty() ? json::object() : json::parse(doc->extraJson, nullptr, false);
    const auto meta = extra.find(kMetaKey);
    if (!extra.is_object() || meta == extra.end() || !meta->is_object())
        return core::makeError(recoveryPath.string() + ": not a recovery file (no \"" + kMetaKey + "\" key)");
    if (info) {
        info->path = recoveryPath;
        const auto document = meta->find("document");
        info->document = document != meta->end() && document->is_string() ? std::optional<fs::path>(document->get<std::string>()) : std::nullopt;
        const auto savedAt = meta->find("savedAt");
        info->savedAt = savedAt != meta->end() && savedAt->is_number_integer() ? savedAt->get<std::int64_t>() : 0;
        const auto stoppedBy = meta->find("stoppedBy");
        info->stoppedBy = stoppedBy != meta->end() && stoppedBy->is_string() ? std::optional(stoppedBy->get<std::string>()) : std::nullopt;
    }
    doc->extraJson = withoutMember(doc->extraJson, kMetaKey);
    return doc;
}

std::optional<RecoveryFile> findRecovery(const fs::path& document) {
    const fs::path absolute = absoluteOf(document);
    std::error_code ec;
    for (const fs::path& candidate : {besideDocument(absolute), inStateDirectory(absolute)}) {
        if (!fs::is_regular_file(candidate, ec)) continue;
        // Any valid recovery file at one of the two places counts, whatever path it records:
        // a folder that was moved keeps its hidden files, and their content is still this
        // document's.
        if (auto info = infoOf(candidate)) return info;
    }
    return std::nullopt;
}

std::vector<RecoveryFile> findUntitledRecoveries() {
    std::vector<RecoveryFile> found;
    std::error_code ec;
    for (fs::directory_iterator it(stateDirectory(), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind("untitled-", 0) != 0 || name.size() < 9 || !name.ends_with(kSuffix)) continue;
        if (auto info = infoOf(it->path()); info && !info->document) found.push_back(*info);
    }
    std::sort(found.begin(), found.end(), [](const RecoveryFile& a, const RecoveryFile& b) { return a.savedAt > b.savedAt; });
    return found;
}

std::string savedAtText(std::int64_t unixSeconds) {
    if (unixSeconds <= 0) return "an unknown time";
    const std::time_t t = static_cast<std::time_t>(unixSeconds);
    std::tm local{};
    char buffer[32];
    if (!::localtime_r(&t, &local) || std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S", &local) == 0)
        return "an unknown time";
    return buffer;
}

std::string describeRecovery(const RecoveryFile& recovery) {
    const std::string what = recovery.document ? recovery.document->string() : std::string("an untitled document");
    const std::string why = recovery.stoppedBy ? " (kept when curvedit was stopped by " + *recovery.stoppedBy + ")" : "";
    return "unsaved changes to " + what + " from " + savedAtText(recovery.savedAt) + why + " in " + recovery.path.string();
}

core::Status removeRecovery(const fs::path& recoveryPath) {
    std::error_code ec;
    fs::remove(recoveryPath, ec);
    if (ec) return core::makeError("cannot remove recovery file " + recoveryPath.string() + ": " + ec.message());
    return core::Ok{};
}

}  // namespace curvedit::io

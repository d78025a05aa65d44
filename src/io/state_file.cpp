#include "io/state_file.h"

#include "io/file_io.h"

#include <system_error>

namespace curvedit::io {

core::Result<std::optional<nlohmann::json>> readStateFile(const std::filesystem::path& file, std::uintmax_t maxBytes) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::optional<nlohmann::json>{};
    auto text = readFileLimited(file, maxBytes);
    if (!text) return text.error();
    nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
    if (doc.is_discarded()) return core::makeError(file.string() + ": not JSON");
    return std::optional<nlohmann::json>(std::move(doc));
}

}  // namespace curvedit::io

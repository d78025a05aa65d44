// PNG encoding into memory with stb_image_write (libstb), then an atomic file write.
#include "io/png_writer.h"

#include "io/file_io.h"

#include <stb_image_write.h>

namespace curvedit::io {
namespace {

void appendToString(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
}

}  // namespace

core::Result<std::string> encodePng(int width, int height, std::span<const std::uint8_t> rgba) {
    if (width < 1 || height < 1)
        return core::makeError("cannot encode a " + std::to_string(width) + "x" +
                               std::to_string(height) + " PNG: the size must be at least 1x1");
    const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    if (rgba.size() != expected)
        return core::makeError("cannot encode a " + std::to_string(width) + "x" +
                               std::to_string(height) + " PNG from " + std::to_string(rgba.size()) +
                               " bytes: RGBA8 needs " + std::to_string(expected));
    std::string png;
    if (stbi_write_png_to_func(appendToString, &png, width, height, 4, rgba.data(), width * 4) == 0)
        return core::makeError("PNG encoder failed for a " + std::to_string(width) + "x" +
                               std::to_string(height) + " picture");
    return png;
}

core::Status writePng(const std::filesystem::path& path, int width, int height,
                      std::span<const std::uint8_t> rgba) {
    auto png = encodePng(width, height, rgba);
    if (!png) return core::makeError("cannot save " + path.string() + ": " + png.error().message);
    return writeFileAtomically(path, png.value());
}

}  // namespace curvedit::io

// PNG files of rendered pictures (`curvedit render -o OUT.png`, Export PNG...), via stb_image_write;
// the file is replaced atomically like every save.
#pragma once
#include "core/result.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace curvedit::io {

/// Encodes width x height RGBA8 pixels, rows from the top (as render::OffscreenTarget::read
/// gives them), as a PNG file image. Refuses sizes that do not match the pixel count.
core::Result<std::string> encodePng(int width, int height, std::span<const std::uint8_t> rgba);

/// encodePng, then writeFileAtomically: "cannot save a.png: Permission denied ..." on failure.
core::Status writePng(const std::filesystem::path& path, int width, int height,
                      std::span<const std::uint8_t> rgba);

}  // namespace curvedit::io

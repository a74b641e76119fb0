// PNG stills written with zlib: 8-bit RGB, no interlace, one IDAT chunk.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rad/render/image.h"

namespace rad::render {

// Encodes `image` as a complete PNG file in memory. @throws RenderError for an empty or
// inconsistent image.
std::vector<uint8_t> EncodePng(const Image& image);

// Writes `image` to `path` through a temporary file in the same folder renamed on success, so a
// failed write never leaves a partial file under `path`. @throws RenderError naming the path and
// the system's reason.
void WritePng(const Image& image, const std::string& path);

}  // namespace rad::render

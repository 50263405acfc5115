// SPDX-License-Identifier: MIT
// PNG image files: RGBA8 read and write, flipping rows so the file shows +y up (Image row 0 is the bottom).
#pragma once

#include "lumigraph/core/image.h"

#include <cstddef>
#include <string>

namespace lumigraph {

/// How hard the encoder works: `small` is libpng at zlib's default level with adaptive filters, `fast` is
/// encode_png_fast (Up filter, libdeflate's fastest level), for sequences whose frames are written while the next
/// ones render. A 512x512 Lego frame: small 76 ms and 288 KB, fast 5-6 ms and 330 KB (libpng's fastest: 20 ms).
enum class PngEncoding { small, fast };

/// Writes `image` to `path` as an 8-bit RGBA PNG, atomically (temporary file, then rename). The file's first row is
/// the image's top row (y = height-1). Throws lumigraph::Error naming the file on failure or for an empty image.
void write_png(const std::string& path, const Image& image, PngEncoding encoding = PngEncoding::small);

/// Reads a PNG of any colour type and bit depth, converted to RGBA8, with row 0 the bottom of the picture.
/// Throws lumigraph::Error naming the file if it is missing, not a PNG, truncated or corrupt.
Image read_png(const std::string& path);

/// True if `bytes` (at least 8) start with the PNG signature.
bool has_png_signature(const unsigned char* bytes, std::size_t size);

} // namespace lumigraph

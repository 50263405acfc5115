// SPDX-License-Identifier: MIT
// JPEG image files (read only), converted to RGBA8 with row 0 the bottom of the picture.
#pragma once

#include "lumigraph/core/image.h"

#include <cstddef>
#include <string>

namespace lumigraph {

/// Reads a baseline or progressive JPEG (greyscale, YCbCr, RGB, CMYK or YCCK) as RGBA8, alpha 255, row 0 = bottom.
/// Strict: any libjpeg warning (truncated data, corrupt segments) is an error, so a damaged file never yields a
/// partly grey picture. Throws lumigraph::Error naming the file.
Image read_jpeg(const std::string& path);

/// True if `bytes` start with the JPEG SOI marker (FF D8 FF).
bool has_jpeg_signature(const unsigned char* bytes, std::size_t size);

} // namespace lumigraph

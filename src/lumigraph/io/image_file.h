// SPDX-License-Identifier: MIT
// Reading an image file of any supported format, chosen by the file's signature rather than its name.
#pragma once

#include "lumigraph/core/image.h"

#include <string>

namespace lumigraph {

/// Reads a PNG or JPEG file (detected from its first bytes) as RGBA8 with row 0 the bottom of the picture.
/// Throws lumigraph::Error naming the file if it is missing, of another format, truncated or corrupt.
Image read_image(const std::string& path);

} // namespace lumigraph

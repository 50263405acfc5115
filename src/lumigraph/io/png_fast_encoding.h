// SPDX-License-Identifier: MIT
// The sequence encoding of a PNG: every row Up-filtered, one zlib stream from libdeflate's fastest level. About 4x
// less CPU than libpng's fastest setting and smaller files: frames of a path are encoded on the cores that render.
#pragma once

#include "lumigraph/core/image.h"

#include <vector>

namespace lumigraph {

/// The bytes of an 8-bit RGBA PNG of `image` (not empty), its first row the image's top row. Any PNG reader
/// decodes it; read_png(write of these bytes) gives `image` back exactly.
std::vector<unsigned char> encode_png_fast(const Image& image);

} // namespace lumigraph

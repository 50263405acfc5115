// SPDX-License-Identifier: MIT
// Reading an image file of any supported format, chosen by the file's signature rather than its name.
#pragma once

#include "lumigraph/core/image.h"

#include <cstdint>
#include <string>

namespace lumigraph {

/// Most bytes one decoded image may take (RGBA8): 16384x16384. A header that claims more is refused before
/// anything is allocated or decoded, however few bytes the file has.
inline constexpr std::uint64_t max_decoded_image_bytes = std::uint64_t(1) << 30;

/// The smaller of max_decoded_image_bytes and half this machine's memory.
std::uint64_t decode_budget_bytes();

/// Throws lumigraph::Error naming the file if a `width` x `height` RGBA8 image exceeds decode_budget_bytes().
void check_decode_budget(const std::string& path, const char* format, std::uint64_t width, std::uint64_t height);

/// Reads a PNG or JPEG file (detected from its first bytes) as RGBA8 with row 0 the bottom of the picture.
/// Throws lumigraph::Error naming the file if it is missing, of another format, truncated or corrupt.
Image read_image(const std::string& path);

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// One BC1 (DXT1) or BC3 (DXT5) block decoded straight into rows of texels, bit for bit what libsquish's Decompress
// gives (its arithmetic, not the GL's), with no intermediate block: the oracle of the SIMD rows of blocks
// (s3tc_block_rows.h), and the decoder of partial blocks at an image's edge and of single samples.
#pragma once

#include "lumigraph/compress/compressed_slab.h"
#include "lumigraph/core/image.h"

#include <cstddef>
#include <cstdint>

namespace lumigraph {

/// Decodes the block at `block` (8 bytes for bc1, 16 for bc3) and writes its top-left `width` x `height` texels
/// (each 1..4; block row y to dst + y * stride) in texels of RGBA8.
void decode_s3tc_block(Codec codec, const std::uint8_t* block, Rgba8* dst, std::size_t stride, int width, int height);

} // namespace lumigraph

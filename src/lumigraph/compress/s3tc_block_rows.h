// SPDX-License-Identifier: MIT
// A row of whole S3TC blocks decoded a SIMD vector of blocks at a time: the decoded-tile cache's inner loop, which
// decodes a moving path's new bands every frame (decode_s3tc_block's bits, checked under every SIMD target).
#pragma once

#include "lumigraph/compress/compressed_slab.h"
#include "lumigraph/core/image.h"

#include <cstddef>

namespace lumigraph {

/// Decodes `count` consecutive whole 4x4 blocks at `blocks` (8 bytes each for bc1, 16 for bc3) into the four texel
/// rows dst + y * stride (y = 0..3), block n's texels at columns 4n .. 4n + 3: what decode_s3tc_block gives each.
void decode_s3tc_block_row(Codec codec, const std::uint8_t* blocks, int count, Rgba8* dst, std::size_t stride);

/// The Highway target decode_s3tc_block_row dispatches to ("AVX3", "AVX2", ...).
const char* s3tc_rows_simd_target();

} // namespace lumigraph

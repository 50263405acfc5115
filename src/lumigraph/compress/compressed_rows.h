// SPDX-License-Identifier: MIT
// Decoding part of a compressed slab: rows of one node image (a decoded-tile cache's unit) or one sample, without
// decoding the rest; and the one check of a payload that makes every later decode safe.
#pragma once

#include "lumigraph/compress/compressed_slab.h"

#include <cstddef>
#include <string>

namespace lumigraph {

/// Throws lumigraph::Error naming `source` unless `slab`'s payload matches its geometry (block bytes, codebook and
/// index counts) and every VQ index lies inside the codebook. After it, decode_node_rows and decode_sample cannot
/// fail.
void validate_compressed_payload(const CompressedSlab& slab, const std::string& source);

/// Rows a decode of node rows must start at (and, except at the image's end, stop at) a multiple of: 4 for BC1 and BC3.
int compressed_row_alignment(const CompressedSlab& slab);

/// Decodes rows [v0, v1) of node image (i, k) into `node_image` (nu samples per row, row 0 at v0 of the image: the
/// rows outside [v0, v1) are not written). v0 must be a multiple of compressed_row_alignment, and v1 too unless it
/// is nv. The payload must have passed validate_compressed_payload.
void decode_node_rows(const CompressedSlab& slab, int i, int k, int v0, int v1, Rgba8* node_image);

/// Sample `n` (= v * nu + u) of node image (i, k), decoded alone (validated payload).
Rgba8 decode_sample(const CompressedSlab& slab, int i, int k, std::size_t n);

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// BC1 (S3TC DXT1) per node image through libsquish: 4x4 texel blocks of 8 bytes, 8:1 on RGBA8.
#pragma once

#include "lumigraph/compress/compressed_slab.h"

#include <cstddef>

namespace lumigraph {

/// libsquish's colour fit: range (fastest), cluster (its default), iterative (best, slowest).
enum class Bc1Quality { range, cluster, iterative };

struct Bc1Options {
    Bc1Quality quality = Bc1Quality::cluster;
};

inline constexpr int bc1_block_side = 4;
inline constexpr std::size_t bc1_block_bytes = 8;

/// Blocks along u and v of one node image: a side that is not a multiple of 4 is padded (edge texels repeated).
inline int bc1_blocks_along(int samples) {
    return (samples + bc1_block_side - 1) / bc1_block_side;
}
/// Bytes of a slab's BC1 blocks: nt * ns * ceil(nv/4) * ceil(nu/4) * 8.
std::size_t bc1_slab_bytes(const SlabGeometry& g);

/// Encodes every node image of `slab` on `pool` (node images in parallel); the same bytes for any thread count.
CompressedSlab encode_bc1(const Slab& slab, const Bc1Options& options, WorkerPool& pool);
/// Decodes `slab` (codec bc1) into `out` (allocated with its geometry). Throws lumigraph::Error naming
/// `source` if the block bytes do not match the geometry.
void decode_bc1(const CompressedSlab& slab, Slab& out, WorkerPool& pool, const std::string& source);

} // namespace lumigraph

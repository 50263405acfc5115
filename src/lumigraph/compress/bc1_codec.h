// SPDX-License-Identifier: MIT
// S3TC per node image through libsquish, 4x4 texel blocks: BC1 (DXT1, 8 bytes, 8:1 on RGBA8, alpha dropped) and BC3
// (DXT5, 16 bytes, 4:1, interpolated alpha kept).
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
inline constexpr std::size_t bc3_block_bytes = 16;
/// Bytes of one 4x4 block of `codec` (bc1 or bc3).
inline std::size_t s3tc_block_bytes(Codec codec) {
    return codec == Codec::bc3 ? bc3_block_bytes : bc1_block_bytes;
}

/// Blocks along u and v of one node image: a side that is not a multiple of 4 is padded (edge texels repeated).
inline int bc1_blocks_along(int samples) {
    return (samples + bc1_block_side - 1) / bc1_block_side;
}
/// Bytes of a slab's blocks of `codec` (bc1 or bc3): nt * ns * ceil(nv/4) * ceil(nu/4) * (8 or 16).
std::size_t s3tc_slab_bytes(const SlabGeometry& g, Codec codec);
/// libsquish's flags for `codec` (bc1 or bc3) with no fit chosen (what libsquish's own decoder takes; the tests use
/// it).
int squish_codec_flags(Codec codec);

/// Encodes every node image of `slab` on `pool` (node images in parallel); the same bytes for any thread count.
CompressedSlab encode_bc1(const Slab& slab, const Bc1Options& options, WorkerPool& pool);
/// The same in BC3: alpha kept (the colour fit as `options` says).
CompressedSlab encode_bc3(const Slab& slab, const Bc1Options& options, WorkerPool& pool);
/// Decodes `slab` (codec bc1 or bc3) into `out` (allocated with its geometry). Throws lumigraph::Error naming
/// `source` if the block bytes do not match the geometry.
void decode_s3tc(const CompressedSlab& slab, Slab& out, WorkerPool& pool, const std::string& source);

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// Vector quantisation of 4D sample blocks (Levoy and Hanrahan 1996): a tree-structured codebook trained by LBG
// splitting (2-means per node) on a seeded sample of blocks, refined by Lloyd steps, searched with a beam.
#pragma once

#include "lumigraph/compress/compressed_slab.h"

#include <cstdint>

namespace lumigraph {

struct VqOptions {
    VqBlockShape block;                 ///< samples per codeword along t, s, v, u
    int codebook_size = 16384;          ///< a power of two, 2..65536 (the tree's leaves)
    std::size_t train_blocks = 1 << 17; ///< blocks sampled for training (all where fewer)
    int split_iterations = 6;           ///< 2-means iterations per tree node
    int refine_iterations = 2;          ///< Lloyd steps on the leaves after the tree is built
    int beam = 4;                       ///< tree nodes kept per level when searching
    std::uint64_t seed = 1;             ///< which blocks are sampled
    bool zstd_indices = false;          ///< store the indices zstd-coded
};

/// Throws lumigraph::Error naming `source` and the option if `options` are out of range.
void validate_vq_options(const VqOptions& options, const std::string& source);

/// Blocks along an axis of `samples` for a block side of `side` (the last block is padded by repeating edge samples).
inline int vq_blocks_along(int samples, int side) {
    return (samples + side - 1) / side;
}
std::size_t vq_index_count(const SlabGeometry& g, const VqBlockShape& block);

/// Trains the codebook and encodes every block, in parallel on `pool`; the same output for any thread count.
CompressedSlab encode_vq(const Slab& slab, const VqOptions& options, WorkerPool& pool);
/// Decodes `slab` (codec vq) into `out` (allocated with its geometry). Throws lumigraph::Error naming `source` on an
/// index past the codebook or sizes that do not match the geometry.
void decode_vq(const CompressedSlab& slab, Slab& out, WorkerPool& pool, const std::string& source);

} // namespace lumigraph

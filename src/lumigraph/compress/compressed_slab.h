// SPDX-License-Identifier: MIT
// One slab's samples in a compressed form (BC1 blocks or a VQ codebook plus indices), as the container stores them.
#pragma once

#include "lumigraph/lightfield/slab.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lumigraph {

class WorkerPool;

enum class Codec { bc1, vq, bc3 };

/// "bc1", "vq" or "bc3": the container's `codec` attribute and the CLI's --codec value.
const char* codec_name(Codec codec);

/// The 4D block a VQ codeword covers: bt x bs ST nodes by bv x bu UV samples.
struct VqBlockShape {
    int bt = 2, bs = 2, bv = 2, bu = 2;
    int samples() const { return bt * bs * bv * bu; }
    bool operator==(const VqBlockShape&) const = default;
};
/// Most samples along one axis of a VQ block.
inline constexpr int max_vq_block_side = 8;
/// Most codewords (indices are uint16).
inline constexpr int max_vq_codebook_size = 65536;

struct CompressedSlab {
    SlabGeometry geometry;
    Codec codec = Codec::bc1;
    /// bc1: 8-byte BC1 (DXT1) blocks, bc3: 16-byte BC3 (DXT5) blocks, [nt][ns][ceil(nv/4)][ceil(nu/4)] (bc1_codec.h).
    std::vector<std::uint8_t> s3tc_blocks;
    /// vq: codebook_size codewords of block.samples() RGBA8 samples ordered [bt][bs][bv][bu][4].
    VqBlockShape block;
    int codebook_size = 0;
    std::vector<std::uint8_t> codebook;
    /// vq: one codeword per block, [ceil(nt/bt)][ceil(ns/bs)][ceil(nv/bv)][ceil(nu/bu)].
    std::vector<std::uint16_t> indices;
    /// vq: whether the container stores the indices zstd-coded (vq_codec.h: zstd_index_bytes).
    bool zstd_indices = false;

    /// The slab's depth map, kept uncompressed (Slab::depth; nullptr: none).
    std::shared_ptr<const std::vector<float>> depth;
    DepthOrigin depth_origin = DepthOrigin::unknown; ///< Slab::depth_origin
    /// Bytes of the compressed payload as held here (before zstd).
    std::uint64_t payload_bytes() const;
};

/// Decodes `slab` into raw RGBA8 samples, node images in parallel on `pool`; a BC1/BC3 slab's result keeps a copy
/// of its blocks (Slab::s3tc_blocks). Throws lumigraph::Error naming `source` where the payload is inconsistent
/// (an index past the codebook, a wrong size).
Slab decode_compressed_slab(const CompressedSlab& slab, WorkerPool& pool, const std::string& source);
/// The same, the result taking the blocks over instead of a copy (a slab decoded as it loads).
Slab decode_compressed_slab(CompressedSlab&& slab, WorkerPool& pool, const std::string& source);

} // namespace lumigraph

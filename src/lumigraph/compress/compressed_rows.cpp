// SPDX-License-Identifier: MIT
#include "lumigraph/compress/compressed_rows.h"

#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/s3tc_block_decoder.h"
#include "lumigraph/compress/s3tc_block_rows.h"
#include "lumigraph/compress/vq_codec.h"
#include "lumigraph/core/error.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace lumigraph {
namespace {

/// VQ blocks along each axis.
struct VqGrid {
    int bt, bs, bv, bu;
    explicit VqGrid(const CompressedSlab& s)
        : bt(vq_blocks_along(s.geometry.nt, s.block.bt)), bs(vq_blocks_along(s.geometry.ns, s.block.bs)),
          bv(vq_blocks_along(s.geometry.nv, s.block.bv)), bu(vq_blocks_along(s.geometry.nu, s.block.bu)) {}
};

/// The codeword row of node (i, k), UV row l, starting at UV block ju: bu samples.
const std::uint8_t* vq_row(const CompressedSlab& s, const VqGrid& grid, int i, int k, int l, int ju) {
    const VqBlockShape& b = s.block;
    const std::size_t n = ((std::size_t(k / b.bt) * grid.bs + i / b.bs) * grid.bv + l / b.bv) * grid.bu + ju;
    const std::size_t dims = std::size_t(b.samples()) * 4;
    return s.codebook.data() + s.indices[n] * dims +
           ((std::size_t(k % b.bt) * b.bs + i % b.bs) * b.bv + l % b.bv) * b.bu * 4;
}

const std::uint8_t* s3tc_node_blocks(const CompressedSlab& s, int i, int k) {
    const SlabGeometry& g = s.geometry;
    const std::size_t node_bytes =
        std::size_t(bc1_blocks_along(g.nu)) * bc1_blocks_along(g.nv) * s3tc_block_bytes(s.codec);
    return s.s3tc_blocks.data() + (std::size_t(k) * g.ns + i) * node_bytes;
}

} // namespace

void validate_compressed_payload(const CompressedSlab& slab, const std::string& source) {
    const SlabGeometry& g = slab.geometry;
    if (slab.codec != Codec::vq) {
        const std::size_t want = s3tc_slab_bytes(g, slab.codec);
        if (slab.s3tc_blocks.size() != want)
            fail("{}: {} blocks: {} bytes, but {}x{} nodes of {}x{} samples need {}", source, codec_name(slab.codec),
                 slab.s3tc_blocks.size(), g.ns, g.nt, g.nu, g.nv, want);
        return;
    }
    const std::size_t dims = std::size_t(slab.block.samples()) * 4;
    if (slab.codebook_size < 1 || slab.codebook.size() != std::size_t(slab.codebook_size) * dims)
        fail("{}: vq codebook: {} bytes, expected {} codewords of {} bytes", source, slab.codebook.size(),
             slab.codebook_size, dims);
    const std::size_t count = vq_index_count(g, slab.block);
    if (slab.indices.size() != count)
        fail("{}: vq indices: {} values, expected {}", source, slab.indices.size(), count);
    const auto worst = std::max_element(slab.indices.begin(), slab.indices.end());
    if (worst != slab.indices.end() && *worst >= slab.codebook_size)
        fail("{}: vq indices: value {} at block {} is past the codebook ({} codewords)", source, *worst,
             worst - slab.indices.begin(), slab.codebook_size);
}

int compressed_row_alignment(const CompressedSlab& slab) {
    return slab.codec == Codec::vq ? 1 : bc1_block_side;
}

void decode_node_rows(const CompressedSlab& slab, int i, int k, int v0, int v1, Rgba8* node_image) {
    const SlabGeometry& g = slab.geometry;
    if (slab.codec != Codec::vq) {
        const int bu = bc1_blocks_along(g.nu);
        const std::uint8_t* blocks = s3tc_node_blocks(slab, i, k);
        const std::size_t block_bytes = s3tc_block_bytes(slab.codec);
        for (int by = v0 / 4; by * 4 < v1; ++by) {
            const std::uint8_t* row = blocks + std::size_t(by) * bu * block_bytes;
            Rgba8* out = node_image + std::size_t(by * 4) * g.nu;
            const int height = std::min(4, v1 - by * 4);
            const int whole = height == 4 ? g.nu / 4 : 0; // the blocks of 4x4 texels inside the image
            decode_s3tc_block_row(slab.codec, row, whole, out, std::size_t(g.nu));
            for (int bx = whole; bx < bu; ++bx)
                decode_s3tc_block(slab.codec, row + std::size_t(bx) * block_bytes, out + bx * 4, std::size_t(g.nu),
                                  std::min(4, g.nu - bx * 4), height);
        }
        return;
    }
    const VqGrid grid(slab);
    const int bu = slab.block.bu;
    for (int l = v0; l < v1; ++l)
        for (int ju = 0; ju < grid.bu; ++ju) {
            const int w = std::min(bu, g.nu - ju * bu);
            std::memcpy(node_image + std::size_t(l) * g.nu + std::size_t(ju) * bu, vq_row(slab, grid, i, k, l, ju),
                        std::size_t(w) * 4);
        }
}

Rgba8 decode_sample(const CompressedSlab& slab, int i, int k, std::size_t n) {
    const SlabGeometry& g = slab.geometry;
    const int u = int(n % std::size_t(g.nu)), v = int(n / std::size_t(g.nu));
    Rgba8 out;
    if (slab.codec != Codec::vq) {
        std::array<Rgba8, 16> texels;
        decode_s3tc_block(slab.codec,
                          s3tc_node_blocks(slab, i, k) +
                              (std::size_t(v / 4) * bc1_blocks_along(g.nu) + u / 4) * s3tc_block_bytes(slab.codec),
                          texels.data(), 4, 4, 4);
        return texels[std::size_t(v % 4 * 4 + u % 4)];
    }
    const int bu = slab.block.bu;
    std::memcpy(&out, vq_row(slab, VqGrid(slab), i, k, v, u / bu) + std::size_t(u % bu) * 4, 4);
    return out;
}

} // namespace lumigraph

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

/// Where UV row l of node (i, k) lies in the VQ blocks: the index of its first block (the rest follow along u) and
/// the row's offset inside each of their codewords.
struct VqRow {
    std::size_t first_block, offset;
};

VqRow vq_row_at(const CompressedSlab& s, const VqGrid& grid, int i, int k, int l) {
    const VqBlockShape& b = s.block;
    return {((std::size_t(k / b.bt) * grid.bs + i / b.bs) * grid.bv + l / b.bv) * grid.bu,
            ((std::size_t(k % b.bt) * b.bs + i % b.bs) * b.bv + l % b.bv) * b.bu * 4};
}

/// The codeword row of node (i, k), UV row l, starting at UV block ju: bu samples.
const std::uint8_t* vq_row(const CompressedSlab& s, const VqGrid& grid, int i, int k, int l, int ju) {
    const VqRow r = vq_row_at(s, grid, i, k, l);
    return s.codebook.data() + s.indices[r.first_block + std::size_t(ju)] * std::size_t(s.block.samples()) * 4 +
           r.offset;
}

/// Row `r`'s blocks 0 .. count - 1 into out, bu samples each (Bu: bu where the compiler may know it, else 0).
template <int Bu> void copy_codeword_rows(const CompressedSlab& s, const VqRow& r, int count, Rgba8* out) {
    const std::size_t bytes = std::size_t(Bu > 0 ? Bu : s.block.bu) * 4, dims = std::size_t(s.block.samples()) * 4;
    const std::uint8_t* row = s.codebook.data() + r.offset;
    const std::uint16_t* index = s.indices.data() + r.first_block;
    auto* dst = reinterpret_cast<std::uint8_t*>(out);
    for (int ju = 0; ju < count; ++ju) std::memcpy(dst + std::size_t(ju) * bytes, row + index[ju] * dims, bytes);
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
    const int bu = slab.block.bu, whole = g.nu / bu; // the blocks wholly inside a row
    for (int l = v0; l < v1; ++l) {
        const VqRow r = vq_row_at(slab, grid, i, k, l);
        Rgba8* out = node_image + std::size_t(l) * g.nu;
        switch (bu) { // copies of a size the compiler knows: one move each
        case 2:
            copy_codeword_rows<2>(slab, r, whole, out);
            break;
        case 4:
            copy_codeword_rows<4>(slab, r, whole, out);
            break;
        default:
            copy_codeword_rows<0>(slab, r, whole, out);
            break;
        }
        for (int ju = whole; ju < grid.bu; ++ju)
            std::memcpy(out + std::size_t(ju) * bu, vq_row(slab, grid, i, k, l, ju), std::size_t(g.nu - ju * bu) * 4);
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

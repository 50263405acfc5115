// SPDX-License-Identifier: MIT
#include "lumigraph/compress/bc1_codec.h"

#include "lumigraph/compress/compressed_rows.h"

#include "lumigraph/core/error.h"
#include "lumigraph/parallel/guided_for.h"

#include <squish.h>

#include <algorithm>
#include <array>

namespace lumigraph {
namespace {

int squish_fit_flags(Bc1Quality quality) {
    switch (quality) {
    case Bc1Quality::range:
        return squish::kColourRangeFit;
    case Bc1Quality::iterative:
        return squish::kColourIterativeClusterFit;
    case Bc1Quality::cluster:
        break;
    }
    return squish::kColourClusterFit;
}

CompressedSlab encode_s3tc(const Slab& slab, Codec codec, const Bc1Options& options, WorkerPool& pool) {
    const SlabGeometry& g = slab.geometry();
    CompressedSlab out;
    out.geometry = g;
    out.depth = slab.shared_depth();
    out.depth_origin = slab.depth_origin();
    out.codec = codec;
    out.s3tc_blocks.resize(s3tc_slab_bytes(g, codec));
    const int bu = bc1_blocks_along(g.nu), bv = bc1_blocks_along(g.nv);
    const std::size_t block_bytes = s3tc_block_bytes(codec);
    const std::size_t node_bytes = std::size_t(bu) * bv * block_bytes;
    const int flags = squish_codec_flags(codec) | squish_fit_flags(options.quality);
    guided_for(pool, std::size_t(g.ns) * g.nt, [&](std::size_t node, int) {
        const int i = int(node % g.ns), k = int(node / g.ns);
        const Rgba8* image = slab.node_image(i, k);
        std::uint8_t* blocks = out.s3tc_blocks.data() + node * node_bytes;
        std::array<Rgba8, 16> texels;
        for (int by = 0; by < bv; ++by)
            for (int bx = 0; bx < bu; ++bx) {
                for (int y = 0; y < 4; ++y)
                    for (int x = 0; x < 4; ++x) {
                        const int l = std::min(by * 4 + y, g.nv - 1), j = std::min(bx * 4 + x, g.nu - 1);
                        texels[std::size_t(y * 4 + x)] = image[std::size_t(l) * g.nu + j];
                    }
                squish::Compress(reinterpret_cast<const squish::u8*>(texels.data()),
                                 blocks + (std::size_t(by) * bu + bx) * block_bytes, flags);
            }
    });
    return out;
}

} // namespace

std::size_t s3tc_slab_bytes(const SlabGeometry& g, Codec codec) {
    return std::size_t(g.nt) * g.ns * bc1_blocks_along(g.nv) * bc1_blocks_along(g.nu) * s3tc_block_bytes(codec);
}

int squish_codec_flags(Codec codec) {
    return codec == Codec::bc3 ? squish::kDxt5 : squish::kDxt1;
}

CompressedSlab encode_bc1(const Slab& slab, const Bc1Options& options, WorkerPool& pool) {
    return encode_s3tc(slab, Codec::bc1, options, pool);
}

CompressedSlab encode_bc3(const Slab& slab, const Bc1Options& options, WorkerPool& pool) {
    return encode_s3tc(slab, Codec::bc3, options, pool);
}

void decode_s3tc(const CompressedSlab& slab, Slab& out, WorkerPool& pool, const std::string& source) {
    const SlabGeometry& g = slab.geometry;
    const std::size_t want = s3tc_slab_bytes(g, slab.codec);
    if (slab.s3tc_blocks.size() != want)
        fail("{}: {} blocks: {} bytes, but {}x{} nodes of {}x{} samples need {}", source, codec_name(slab.codec),
             slab.s3tc_blocks.size(), g.ns, g.nt, g.nu, g.nv, want);
    guided_for(pool, std::size_t(g.ns) * g.nt, [&](std::size_t node, int) {
        const int i = int(node % g.ns), k = int(node / g.ns);
        decode_node_rows(slab, i, k, 0, g.nv, out.mutable_node_image(i, k));
    });
}

} // namespace lumigraph

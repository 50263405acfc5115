// SPDX-License-Identifier: MIT
#include "lumigraph/compress/compressed_slab.h"

#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/vq_codec.h"

#include <utility>

namespace lumigraph {

const char* codec_name(Codec codec) {
    return codec == Codec::bc1 ? "bc1" : codec == Codec::bc3 ? "bc3" : "vq";
}

std::uint64_t CompressedSlab::payload_bytes() const {
    return s3tc_blocks.size() + codebook.size() + indices.size() * sizeof(std::uint16_t);
}

namespace {
Slab decode_samples(const CompressedSlab& slab, WorkerPool& pool, const std::string& source) {
    Slab out = Slab::allocate(slab.geometry);
    if (slab.codec != Codec::vq)
        decode_s3tc(slab, out, pool, source);
    else
        decode_vq(slab, out, pool, source);
    out.set_depth(slab.depth, slab.depth_origin, source);
    return out;
}
} // namespace

Slab decode_compressed_slab(const CompressedSlab& slab, WorkerPool& pool, const std::string& source) {
    Slab out = decode_samples(slab, pool, source);
    if (slab.codec != Codec::vq)
        out.set_s3tc_blocks(
            {int(s3tc_block_bytes(slab.codec)), std::make_shared<const std::vector<std::uint8_t>>(slab.s3tc_blocks)});
    return out;
}

Slab decode_compressed_slab(CompressedSlab&& slab, WorkerPool& pool, const std::string& source) {
    Slab out = decode_samples(slab, pool, source);
    if (slab.codec != Codec::vq)
        out.set_s3tc_blocks({int(s3tc_block_bytes(slab.codec)),
                             std::make_shared<const std::vector<std::uint8_t>>(std::move(slab.s3tc_blocks))});
    return out;
}

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// The block layouts are S3TC's (EXT_texture_compression_s3tc); the rounding of the interpolated colours and alphas
// is libsquish's (integer division of the 8-bit expanded endpoints), so that images decoded here and by libsquish
// are identical (s3tc_block_decoder_test compares them on every kind of block).
#include "lumigraph/compress/s3tc_block_decoder.h"

#include <cstring>

namespace lumigraph {
namespace {

/// A 5:6:5 endpoint expanded to 8 bits per channel by bit replication; alpha 255.
Rgba8 expand_565(unsigned v) {
    const unsigned r = (v >> 11) & 31u, g = (v >> 5) & 63u, b = v & 31u;
    return {std::uint8_t(r << 3 | r >> 2), std::uint8_t(g << 2 | g >> 4), std::uint8_t(b << 3 | b >> 2), 255};
}

std::uint8_t mix(unsigned a, unsigned b, unsigned wa, unsigned wb, unsigned d) {
    return std::uint8_t((wa * a + wb * b) / d);
}

} // namespace

void decode_s3tc_block(Codec codec, const std::uint8_t* block, Rgba8* dst, std::size_t stride, int width, int height) {
    const bool bc3 = codec == Codec::bc3;
    const std::uint8_t* colour = bc3 ? block + 8 : block;
    const unsigned a = unsigned(colour[0]) | unsigned(colour[1]) << 8;
    const unsigned b = unsigned(colour[2]) | unsigned(colour[3]) << 8;
    Rgba8 palette[4] = {expand_565(a), expand_565(b), {}, {}};
    const Rgba8 c = palette[0], d = palette[1];
    if (!bc3 && a <= b) { // three colours and transparent black
        palette[2] = {mix(c.r, d.r, 1, 1, 2), mix(c.g, d.g, 1, 1, 2), mix(c.b, d.b, 1, 1, 2), 255};
        palette[3] = {0, 0, 0, 0};
    } else {
        palette[2] = {mix(c.r, d.r, 2, 1, 3), mix(c.g, d.g, 2, 1, 3), mix(c.b, d.b, 2, 1, 3), 255};
        palette[3] = {mix(c.r, d.r, 1, 2, 3), mix(c.g, d.g, 1, 2, 3), mix(c.b, d.b, 1, 2, 3), 255};
    }
    std::uint8_t alphas[8] = {};
    std::uint64_t alpha_bits = 0; // 16 indices of 3 bits, texel 0 lowest
    if (bc3) {
        const unsigned a0 = block[0], a1 = block[1];
        alphas[0] = std::uint8_t(a0);
        alphas[1] = std::uint8_t(a1);
        if (a0 <= a1) { // five interpolated alphas, then 0 and 255
            for (unsigned i = 1; i < 5; ++i) alphas[1 + i] = mix(a0, a1, 5 - i, i, 5);
            alphas[6] = 0;
            alphas[7] = 255;
        } else {
            for (unsigned i = 1; i < 7; ++i) alphas[1 + i] = mix(a0, a1, 7 - i, i, 7);
        }
        for (int n = 0; n < 6; ++n) alpha_bits |= std::uint64_t(block[2 + n]) << (8 * n);
    }
    for (int y = 0; y < height; ++y) {
        const unsigned row = colour[4 + y]; // 2 bits a texel, texel 0 lowest
        Rgba8* out = dst + std::size_t(y) * stride;
        for (int x = 0; x < width; ++x) {
            Rgba8 t = palette[(row >> (2 * x)) & 3u];
            if (bc3) t.a = alphas[(alpha_bits >> (3 * (4 * y + x))) & 7u];
            out[x] = t;
        }
    }
}

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// decode_s3tc_block_row against decode_s3tc_block (itself checked against libsquish), under every SIMD target: rows of
// random blocks of every length around the vector sizes, every endpoint pair of every channel and every alpha pair
// (the palette's divisions over their whole range), and nothing written outside the row's four texel rows; the
// cache's band decode (decode_node_rows) of node images whose sides are not multiples of 4, block by block.
#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/compressed_rows.h"
#include "lumigraph/compress/s3tc_block_decoder.h"
#include "lumigraph/compress/s3tc_block_rows.h"
#include "lumigraph/lightfield/light_field.h"
#include "support/simd_targets.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

/// Decodes `count` blocks both ways into rows of `stride` texels (one guard row above and below, guard columns right)
/// and returns how many channels differ anywhere, guards included.
int differences(Codec codec, const std::vector<std::uint8_t>& blocks, int count, int stride) {
    const Rgba8 guard{1, 2, 3, 4};
    std::vector<Rgba8> want(std::size_t(stride) * 6, guard), got = want;
    for (int n = 0; n < count; ++n)
        decode_s3tc_block(codec, blocks.data() + std::size_t(n) * s3tc_block_bytes(codec), want.data() + stride + 4 * n,
                          std::size_t(stride), 4, 4);
    decode_s3tc_block_row(codec, blocks.data(), count, got.data() + stride, std::size_t(stride));
    int n = 0;
    for (std::size_t t = 0; t < want.size(); ++t)
        n += (want[t].r != got[t].r) + (want[t].g != got[t].g) + (want[t].b != got[t].b) + (want[t].a != got[t].a);
    return n;
}

std::vector<std::uint8_t> random_blocks(Codec codec, int count, std::mt19937& rng) {
    std::vector<std::uint8_t> out(std::size_t(count) * s3tc_block_bytes(codec));
    for (std::uint8_t& b : out) b = std::uint8_t(rng());
    return out;
}

} // namespace

TEST(S3tcBlockRows, DispatchFollowsTheForcedTarget) {
    for_each_simd_target([](const std::string& name) { EXPECT_EQ(s3tc_rows_simd_target(), name); });
}

TEST(S3tcBlockRows, RowsOfRandomBlocksDecodeAsEachBlockDoes) {
    std::mt19937 rng(5);
    for_each_simd_target([&](const std::string&) {
        for (const Codec codec : {Codec::bc1, Codec::bc3})
            for (int count = 0; count <= 70; ++count) {
                const std::vector<std::uint8_t> blocks = random_blocks(codec, count, rng);
                EXPECT_EQ(differences(codec, blocks, count, 4 * count + 3), 0)
                    << (codec == Codec::bc1 ? "bc1" : "bc3") << ", " << count << " blocks";
            }
    });
}

TEST(S3tcBlockRows, EveryEndpointPairAndAlphaPairDecodesAsEachBlockDoes) {
    // Colour: every pair of green values (6 bits), with red and blue taking the low 5 bits of the same numbers, in
    // both orders, so each channel sees every pair of its values in both bc1 modes and in bc3. Alpha: every pair.
    std::mt19937 rng(9);
    for_each_simd_target([&](const std::string&) {
        for (const Codec codec : {Codec::bc1, Codec::bc3}) {
            const std::size_t size = s3tc_block_bytes(codec), colour = codec == Codec::bc3 ? 8 : 0;
            const int count = codec == Codec::bc3 ? 256 * 256 : 64 * 64;
            std::vector<std::uint8_t> blocks = random_blocks(codec, count, rng);
            for (int n = 0; n < count; ++n) {
                std::uint8_t* b = blocks.data() + std::size_t(n) * size;
                const unsigned x = unsigned(n) % 64, y = unsigned(n) / 64 % 64;
                const unsigned c0 = (x % 32) << 11 | x << 5 | (x % 32), c1 = (y % 32) << 11 | y << 5 | (y % 32);
                b[colour + 0] = std::uint8_t(c0), b[colour + 1] = std::uint8_t(c0 >> 8);
                b[colour + 2] = std::uint8_t(c1), b[colour + 3] = std::uint8_t(c1 >> 8);
                if (codec == Codec::bc3) b[0] = std::uint8_t(n % 256), b[1] = std::uint8_t(n / 256);
            }
            // Rows of 64 blocks (the width of a 256-sample node image).
            for (int row = 0; row < count / 64; ++row) {
                const std::vector<std::uint8_t> part(blocks.begin() + std::ptrdiff_t(row * 64 * size),
                                                     blocks.begin() + std::ptrdiff_t((row + 1) * 64 * size));
                ASSERT_EQ(differences(codec, part, 64, 4 * 64), 0)
                    << (codec == Codec::bc1 ? "bc1" : "bc3") << ", row " << row;
            }
        }
    });
}

TEST(S3tcBlockRows, BandsOfImagesWithPartialBlocksDecodeBlockByBlock) {
    // 151 x 14 samples: 37 whole blocks and a 3-texel one along u (so AVX-512's 16 blocks a vector run twice with a
    // tail), three whole block rows and a 2-row one along v; bands of 4 and 8 rows.
    std::mt19937 rng(13);
    for_each_simd_target([&](const std::string&) {
        for (const Codec codec : {Codec::bc1, Codec::bc3}) {
            CompressedSlab c;
            c.geometry = benchmark_slab_geometry(2, 1, 151, 14);
            c.codec = codec;
            c.s3tc_blocks =
                random_blocks(codec, int(s3tc_slab_bytes(c.geometry, codec) / s3tc_block_bytes(codec)), rng);
            const SlabGeometry& g = c.geometry;
            const int bu = bc1_blocks_along(g.nu), bv = bc1_blocks_along(g.nv);
            for (int i = 0; i < g.ns; ++i) {
                std::vector<Rgba8> want(g.node_pixels());
                const std::uint8_t* node = c.s3tc_blocks.data() + std::size_t(i) * bu * bv * s3tc_block_bytes(codec);
                for (int by = 0; by < bv; ++by)
                    for (int bx = 0; bx < bu; ++bx)
                        decode_s3tc_block(codec, node + std::size_t(by * bu + bx) * s3tc_block_bytes(codec),
                                          want.data() + std::size_t(by * 4) * g.nu + bx * 4, std::size_t(g.nu),
                                          std::min(4, g.nu - bx * 4), std::min(4, g.nv - by * 4));
                for (const int rows : {4, 8}) {
                    std::vector<Rgba8> got(g.node_pixels());
                    for (int v0 = 0; v0 < g.nv; v0 += rows)
                        decode_node_rows(c, i, 0, v0, std::min(g.nv, v0 + rows), got.data());
                    int differing = 0;
                    for (std::size_t t = 0; t < want.size(); ++t) differing += !(want[t] == got[t]);
                    EXPECT_EQ(differing, 0)
                        << (codec == Codec::bc1 ? "bc1" : "bc3") << " node " << i << ", bands of " << rows;
                }
            }
        }
    });
}

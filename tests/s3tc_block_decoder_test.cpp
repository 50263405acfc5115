// SPDX-License-Identifier: MIT
// decode_s3tc_block against libsquish's Decompress, the oracle: every texel of random BC1 and BC3 blocks (both colour
// modes, both alpha modes, equal endpoints) and of blocks libsquish encoded itself; a partial block writes its corner
// only.
#include "lumigraph/compress/s3tc_block_decoder.h"

#include <gtest/gtest.h>
#include <squish.h>

#include <array>
#include <cstdint>
#include <random>

using namespace lumigraph;

namespace {

std::array<Rgba8, 16> squish_decode(Codec codec, const std::uint8_t* block) {
    std::array<Rgba8, 16> out{};
    squish::Decompress(reinterpret_cast<squish::u8*>(out.data()), block,
                       codec == Codec::bc1 ? squish::kDxt1 : squish::kDxt5);
    return out;
}

std::array<Rgba8, 16> our_decode(Codec codec, const std::uint8_t* block) {
    std::array<Rgba8, 16> out{};
    decode_s3tc_block(codec, block, out.data(), 4, 4, 4);
    return out;
}

int differing_channels(const std::array<Rgba8, 16>& a, const std::array<Rgba8, 16>& b) {
    int n = 0;
    for (std::size_t i = 0; i < 16; ++i)
        n += (a[i].r != b[i].r) + (a[i].g != b[i].g) + (a[i].b != b[i].b) + (a[i].a != b[i].a);
    return n;
}

} // namespace

TEST(S3tcBlockDecoder, RandomBlocksDecodeAsLibsquishDecodesThem) {
    std::mt19937 rng(7);
    for (const Codec codec : {Codec::bc1, Codec::bc3}) {
        int modes[2][2] = {}; // [colour a <= b][alpha a0 <= a1] seen
        for (int n = 0; n < 20000; ++n) {
            std::uint8_t block[16];
            for (std::uint8_t& byte : block) byte = std::uint8_t(rng());
            const std::size_t colour = codec == Codec::bc3 ? 8 : 0;
            if (n % 97 == 0) { // equal endpoints, and an alpha pair equal too
                block[colour + 2] = block[colour + 0];
                block[colour + 3] = block[colour + 1];
                block[1] = block[0];
            }
            const unsigned a = block[colour] | block[colour + 1] << 8, b = block[colour + 2] | block[colour + 3] << 8;
            ++modes[a <= b][block[0] <= block[1]];
            ASSERT_EQ(differing_channels(our_decode(codec, block), squish_decode(codec, block)), 0)
                << (codec == Codec::bc1 ? "bc1" : "bc3") << " block " << n;
        }
        for (const auto& m : modes)
            for (const int seen : m) EXPECT_GT(seen, 100);
    }
}

TEST(S3tcBlockDecoder, BlocksLibsquishEncodedDecodeAsItDecodesThem) {
    std::mt19937 rng(11);
    for (const Codec codec : {Codec::bc1, Codec::bc3})
        for (int n = 0; n < 2000; ++n) {
            std::array<Rgba8, 16> texels{};
            const Rgba8 base{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
            for (Rgba8& t : texels) // smooth blocks, as images give, with some noise and alpha
                t = {std::uint8_t(base.r + rng() % 24), std::uint8_t(base.g + rng() % 24),
                     std::uint8_t(base.b + rng() % 24), std::uint8_t(n % 3 == 0 ? 255 : base.a + rng() % 64)};
            std::uint8_t block[16];
            squish::Compress(reinterpret_cast<const squish::u8*>(texels.data()), block,
                             codec == Codec::bc1 ? squish::kDxt1 : squish::kDxt5);
            ASSERT_EQ(differing_channels(our_decode(codec, block), squish_decode(codec, block)), 0) << n;
        }
}

TEST(S3tcBlockDecoder, APartialBlockWritesItsCornerOnly) {
    std::mt19937 rng(3);
    for (const Codec codec : {Codec::bc1, Codec::bc3})
        for (int w = 1; w <= 4; ++w)
            for (int h = 1; h <= 4; ++h) {
                std::uint8_t block[16];
                for (std::uint8_t& byte : block) byte = std::uint8_t(rng());
                const std::array<Rgba8, 16> whole = squish_decode(codec, block);
                const Rgba8 guard{1, 2, 3, 4};
                std::array<Rgba8, 7 * 5> rows;
                rows.fill(guard);
                decode_s3tc_block(codec, block, rows.data(), 7, w, h);
                for (int y = 0; y < 5; ++y)
                    for (int x = 0; x < 7; ++x) {
                        const Rgba8 got = rows[std::size_t(y * 7 + x)];
                        const Rgba8 want = x < w && y < h ? whole[std::size_t(y * 4 + x)] : guard;
                        EXPECT_TRUE(got.r == want.r && got.g == want.g && got.b == want.b && got.a == want.a)
                            << w << "x" << h << " at " << x << "," << y;
                    }
            }
}

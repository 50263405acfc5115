// SPDX-License-Identifier: MIT
// Each lane is one block: its palette from its endpoints (libsquish's rounding: integer division, here by multiplying
// and shifting, exact over the range of the sums), then each of its 16 texels picked by its index bits, and the four
// texels of a row written interleaved with the other lanes' (block n's at 4n).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lumigraph/compress/s3tc_block_rows.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/s3tc_block_decoder.h"
#include "lumigraph/compress/s3tc_block_rows.h"

#include <cstdint>
#include <type_traits>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace s3tc_rows { // (per target; keep these lane types apart from other kernels')

using D = hn::ScalableTag<std::uint32_t>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

/// x / divisor for 0 <= x <= 255 * divisor, as (x * multiplier) >> shift (exact there: s3tc_block_rows_test).
template <unsigned Multiplier, int Shift> HWY_INLINE V divide(V x) {
    return hn::ShiftRight<Shift>(hn::Mul(x, hn::Set(D(), Multiplier)));
}
HWY_INLINE V third(V x) {
    return divide<683, 11>(x);
}

/// The 8-bit channels of a 5:6:5 colour by bit replication: red, green, blue.
HWY_INLINE void expand_565(V c, V& r, V& g, V& b) {
    const D d;
    r = hn::And(hn::ShiftRight<11>(c), hn::Set(d, 31));
    g = hn::And(hn::ShiftRight<5>(c), hn::Set(d, 63));
    b = hn::And(c, hn::Set(d, 31));
    r = hn::Or(hn::ShiftLeft<3>(r), hn::ShiftRight<2>(r));
    g = hn::Or(hn::ShiftLeft<2>(g), hn::ShiftRight<4>(g));
    b = hn::Or(hn::ShiftLeft<3>(b), hn::ShiftRight<2>(b));
}

HWY_INLINE V pack(V r, V g, V b, V a) {
    return hn::Or(hn::Or(r, hn::ShiftLeft<8>(g)), hn::Or(hn::ShiftLeft<16>(b), hn::ShiftLeft<24>(a)));
}

/// The four palette colours of each lane's colour block (endpoints: colour 0 in the low 16 bits): four colours for
/// bc3's colour blocks always, for bc1's where colour 0 > colour 1, else three and transparent black.
HWY_INLINE void palette(V endpoints, bool bc3, V p[4]) {
    const D d;
    const V c0 = hn::And(endpoints, hn::Set(d, 0xFFFF)), c1 = hn::ShiftRight<16>(endpoints);
    V r0, g0, b0, r1, g1, b1;
    expand_565(c0, r0, g0, b0);
    expand_565(c1, r1, g1, b1);
    const V opaque = hn::Set(d, 255);
    p[0] = pack(r0, g0, b0, opaque);
    p[1] = pack(r1, g1, b1, opaque);
    // Four colours: (2 c0 + c1) / 3 and (c0 + 2 c1) / 3; three: (c0 + c1) / 2 and transparent black.
    auto two_thirds = [](V a, V b) { return third(hn::Add(hn::Add(a, a), b)); };
    const V p2_four = pack(two_thirds(r0, r1), two_thirds(g0, g1), two_thirds(b0, b1), opaque);
    const V p3_four = pack(two_thirds(r1, r0), two_thirds(g1, g0), two_thirds(b1, b0), opaque);
    if (bc3) {
        p[2] = p2_four;
        p[3] = p3_four;
        return;
    }
    auto half = [](V a, V b) { return hn::ShiftRight<1>(hn::Add(a, b)); };
    const M four = hn::Gt(c0, c1);
    p[2] = hn::IfThenElse(four, p2_four, pack(half(r0, r1), half(g0, g1), half(b0, b1), opaque));
    p[3] = hn::IfThenElseZero(four, p3_four);
}

/// Texel t's colour: palette entry (indices >> 2t) & 3.
template <int T> HWY_INLINE V colour_of(V indices, const V p[4]) {
    const D d;
    const M lo = hn::TestBit(indices, hn::Set(d, 1u << (2 * T))), hi = hn::TestBit(indices, hn::Set(d, 2u << (2 * T)));
    return hn::IfThenElse(hi, hn::IfThenElse(lo, p[3], p[2]), hn::IfThenElse(lo, p[1], p[0]));
}

/// The eight alphas of each lane's bc3 alpha block (a0 in bits 0-7, a1 in 8-15 of `ends`).
HWY_INLINE void alpha_palette(V ends, V alpha[8]) {
    const D d;
    const V a0 = hn::And(ends, hn::Set(d, 0xFF)), a1 = hn::And(hn::ShiftRight<8>(ends), hn::Set(d, 0xFF));
    const M six = hn::Gt(a0, a1); // six interpolated alphas; else four, then 0 and 255
    alpha[0] = a0;
    alpha[1] = a1;
    auto mix = [&](unsigned wa, unsigned wb) {
        return hn::Add(hn::Mul(a0, hn::Set(d, wa)), hn::Mul(a1, hn::Set(d, wb)));
    };
    for (unsigned i = 1; i < 7; ++i) {
        const V sixth = divide<2341, 14>(mix(7 - i, i));                                          // / 7
        const V fifth = i < 5 ? divide<1639, 13>(mix(5 - i, i)) : hn::Set(d, i == 5 ? 0u : 255u); // / 5
        alpha[1 + i] = hn::IfThenElse(six, sixth, fifth);
    }
}

/// Texel t's alpha: alpha palette entry of the 3 bits at bit 3t of the 48 index bits (bits 0-15 in the high half
/// of `lo`, 16-47 in `hi`).
template <int T> HWY_INLINE V alpha_of(V lo, V hi, const V alpha[8]) {
    const D d;
    constexpr int bit = 3 * T;
    V index;
    if constexpr (bit + 3 <= 16) {
        index = hn::ShiftRight<16 + bit>(lo);
    } else if constexpr (bit >= 16) {
        index = hn::ShiftRight<bit - 16>(hi);
    } else {
        index = hn::Or(hn::ShiftRight<16 + bit>(lo), hn::ShiftLeft<16 - bit>(hi));
    }
    const M b0 = hn::TestBit(index, hn::Set(d, 1)), b1 = hn::TestBit(index, hn::Set(d, 2)),
            b2 = hn::TestBit(index, hn::Set(d, 4));
    const V low = hn::IfThenElse(b1, hn::IfThenElse(b0, alpha[3], alpha[2]), hn::IfThenElse(b0, alpha[1], alpha[0]));
    const V high = hn::IfThenElse(b1, hn::IfThenElse(b0, alpha[7], alpha[6]), hn::IfThenElse(b0, alpha[5], alpha[4]));
    return hn::IfThenElse(b2, high, low);
}

template <bool Bc3> HWY_INLINE void decode_vector(const std::uint8_t* blocks, std::uint32_t* dst, std::size_t stride) {
    const D d;
    V endpoints, indices, alpha_lo, alpha_hi;
    const auto* words = reinterpret_cast<const std::uint32_t*>(blocks);
    if constexpr (Bc3) {
        hn::LoadInterleaved4(d, words, alpha_lo, alpha_hi, endpoints, indices);
    } else {
        hn::LoadInterleaved2(d, words, endpoints, indices);
    }
    V p[4];
    palette(endpoints, Bc3, p);
    V alpha[8];
    if constexpr (Bc3) alpha_palette(alpha_lo, alpha);
    const V rgb = hn::Set(d, 0x00FFFFFFu);
    auto texel = [&](auto t) {
        constexpr int T = decltype(t)::value;
        const V c = colour_of<T>(indices, p);
        if constexpr (!Bc3)
            return c;
        else
            return hn::Or(hn::And(c, rgb), hn::ShiftLeft<24>(alpha_of<T>(alpha_lo, alpha_hi, alpha)));
    };
    using std::integral_constant;
    auto row = [&](auto y) {
        constexpr int Y = decltype(y)::value;
        hn::StoreInterleaved4(texel(integral_constant<int, 4 * Y>()), texel(integral_constant<int, 4 * Y + 1>()),
                              texel(integral_constant<int, 4 * Y + 2>()), texel(integral_constant<int, 4 * Y + 3>()), d,
                              dst + Y * stride);
    };
    row(integral_constant<int, 0>());
    row(integral_constant<int, 1>());
    row(integral_constant<int, 2>());
    row(integral_constant<int, 3>());
}

} // namespace s3tc_rows

void DecodeBlockRow(Codec codec, const std::uint8_t* blocks, int count, Rgba8* dst, std::size_t stride) {
    using namespace s3tc_rows;
    const int lanes = int(hn::Lanes(D()));
    const bool bc3 = codec == Codec::bc3;
    const std::size_t block_bytes = s3tc_block_bytes(codec);
    auto* words = reinterpret_cast<std::uint32_t*>(dst);
    int n = 0;
    for (; n + lanes <= count; n += lanes) {
        const std::uint8_t* at = blocks + std::size_t(n) * block_bytes;
        if (bc3)
            decode_vector<true>(at, words + 4 * n, stride);
        else
            decode_vector<false>(at, words + 4 * n, stride);
    }
    for (; n < count; ++n) decode_s3tc_block(codec, blocks + std::size_t(n) * block_bytes, dst + 4 * n, stride, 4, 4);
}

const char* TargetName() {
    return hwy::TargetName(HWY_TARGET);
}

} // namespace lumigraph::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lumigraph {

HWY_EXPORT(DecodeBlockRow);
HWY_EXPORT(TargetName);

void decode_s3tc_block_row(Codec codec, const std::uint8_t* blocks, int count, Rgba8* dst, std::size_t stride) {
    HWY_DYNAMIC_DISPATCH(DecodeBlockRow)(codec, blocks, count, dst, stride);
}

const char* s3tc_rows_simd_target() {
    return HWY_DYNAMIC_DISPATCH(TargetName)();
}

} // namespace lumigraph
#endif

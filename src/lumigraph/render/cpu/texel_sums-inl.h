// SPDX-License-Identifier: MIT
// Weighted sums of RGBA8 texels in 16-bit fixed point, shared by the rt and sw kernels, with the texels fetched either
// by gathers or, when a vector's lanes all fall in one row of a few node images, by permutes of one contiguous window
// of each row. Highway per-target header: include it after <hwy/highway.h> in a kernel.
//
// Fixed point (docs/architecture.md "Fixed-point sums"): weights are Q15 (w * 32767, rounded), duplicated into both
// 16-bit halves of a 32-bit lane; a texel's channels are split into (R, B) and (G, A) pairs scaled by 2^7 so that one
// 16-bit multiply with rounding (pmulhrsw) weights two channels at once and 32-bit adds sum them without carries.
// Integer sums do not depend on the order of the terms, so every fetch path gives the same bits.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_TEXEL_SUMS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_TEXEL_SUMS_INL_H_
#undef LUMIGRAPH_RENDER_CPU_TEXEL_SUMS_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_TEXEL_SUMS_INL_H_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Weights in [0, 1] as Q15 in both 16-bit halves of each lane.
template <class DF> HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> q15(DF df, hn::Vec<DF> w) {
    const hn::RebindToUnsigned<DF> du;
    const auto q = hn::BitCast(du, hn::NearestInt(hn::Mul(w, hn::Set(df, 32767.0f))));
    return hn::Or(q, hn::ShiftLeft<16>(q));
}

/// One minus Q15 weights (both halves): the two weights of a linear blend then sum to exactly 32767.
template <class VU> HWY_INLINE VU q15_complement(VU w) {
    return hn::Sub(hn::Set(hn::DFromV<VU>(), 0x7FFF7FFFu), w);
}

/// Both 16-bit halves of a times those of b, Q15 with rounding: (a * b + 2^14) >> 15 per half (pmulhrsw). Every
/// operand here is non-negative and below 2^15.
template <class VU> HWY_INLINE VU q15_mul(VU a, VU b) {
    const hn::DFromV<VU> du;
#if HWY_TARGET == HWY_SCALAR
    // One 32-bit lane has no 16-bit view here: the same arithmetic, half by half.
    const auto low = hn::Set(du, 0xFFFFu), round = hn::Set(du, 1u << 14);
    const auto lo = hn::ShiftRight<15>(hn::Add(hn::Mul(hn::And(a, low), hn::And(b, low)), round));
    const auto hi = hn::ShiftRight<15>(hn::Add(hn::Mul(hn::ShiftRight<16>(a), hn::ShiftRight<16>(b)), round));
    return hn::Or(lo, hn::ShiftLeft<16>(hi));
#else
    const hn::Repartition<std::int16_t, decltype(du)> d16;
    return hn::BitCast(du, hn::MulFixedPoint15(hn::BitCast(d16, a), hn::BitCast(d16, b)));
#endif
}

/// RGBA sums of weighted RGBA8 words (little-endian R, G, B, A), 1/128 of a level per unit.
template <class DF> struct RgbaQ15 {
    using DU = hn::RebindToUnsigned<DF>;
    using VU = hn::Vec<DU>;
    VU rb, ga; ///< R and B, G and A: one 16-bit sum per half

    explicit RgbaQ15(DF) : rb(hn::Zero(DU())), ga(hn::Zero(DU())) {}
    RgbaQ15(VU rb_sums, VU ga_sums) : rb(rb_sums), ga(ga_sums) {}

    /// R and B of RGBA8 words, each times 2^7 in its own 16-bit half (bits 7..14).
    static HWY_INLINE VU rb_of(VU t) { return hn::And(hn::ShiftLeft<7>(t), hn::Set(DU(), 0x7F807F80u)); }
    /// G and A likewise.
    static HWY_INLINE VU ga_of(VU t) { return hn::And(hn::ShiftRight<1>(t), hn::Set(DU(), 0x7F807F80u)); }

    /// Adds t weighted by w (Q15 in both halves).
    HWY_INLINE void add(VU t, VU w) {
        rb = hn::Add(rb, q15_mul(rb_of(t), w));
        ga = hn::Add(ga, q15_mul(ga_of(t), w));
    }

    /// RGBA8 words, rounded to nearest. Rounded weights may sum to a little over one: a sum that rounds to 256
    /// saturates to 255 (every sum stays below 256.1 levels).
    HWY_INLINE VU pack() const {
        const DU du;
#if HWY_TARGET == HWY_SCALAR
        const auto round = hn::Set(du, 0x00400040u), m = hn::Set(du, 0x01FF01FFu), carry = hn::Set(du, 0x00010001u);
        auto to8 = [&](VU v) {
            const auto x = hn::And(hn::ShiftRight<7>(hn::Add(v, round)), m);
            return hn::Sub(x, hn::And(hn::ShiftRight<8>(x), carry));
        };
#else
        // (v + 64) >> 7 per half is v * 2^8 in Q15 with rounding.
        const hn::Repartition<std::uint16_t, DU> d16;
        const auto scale = hn::Set(du, 0x01000100u);
        auto to8 = [&](VU v) {
            return hn::BitCast(du, hn::Min(hn::BitCast(d16, q15_mul(v, scale)), hn::Set(d16, 255)));
        };
#endif
        return hn::Or(to8(rb), hn::ShiftLeft<8>(to8(ga)));
    }
};

/// The lanes' bilinear UV footprint, the same in every node image of a slab.
template <class DF> struct UvTaps {
    using VI = hn::Vec<hn::RebindToSigned<DF>>;
    using VU = hn::Vec<hn::RebindToUnsigned<DF>>;
    VU w00, w10, w01, w11;   ///< Q15 weights of texels (j0, l0), (j0+1, l0), (j0, l0+1), (j0+1, l0+1)
    VI j0, l0;               ///< the lower texel column and row
    VI index;                ///< l0 * nu + j0
    std::int32_t step_u = 0; ///< to texel j0 + 1: 0 where the image has one column
    std::int32_t step_v = 0; ///< to texel l0 + 1: 0 where the image has one row, else nu
};

/// One axis of a bilinear footprint: each lane's lower texel index and the Q15 weights of the next texel (f) and of
/// the lower one (g), at continuous coordinate x along an axis of n texels, clamped to its edge.
template <class DF> struct LinearTaps {
    hn::Vec<hn::RebindToSigned<DF>> lower;
    hn::Vec<hn::RebindToUnsigned<DF>> f, g;
};

template <class DF> HWY_INLINE LinearTaps<DF> linear_taps(DF df, hn::Vec<DF> x, int n) {
    const hn::RebindToSigned<DF> di;
    const auto c = hn::Min(hn::Max(x, hn::Zero(df)), hn::Set(df, float(n - 1)));
    const auto c0 = hn::Min(hn::Floor(c), hn::Set(df, float(n > 1 ? n - 2 : 0)));
    const auto f = q15(df, hn::Sub(c, c0));
    return {hn::ConvertTo(di, c0), f, q15_complement(f)};
}

/// The bilinear footprint of the taps along x (columns) and y (rows) of an nx x ny image.
template <class DF>
HWY_INLINE UvTaps<DF> bilinear_taps(DF, const LinearTaps<DF>& x, const LinearTaps<DF>& y, int nx, int ny) {
    const hn::RebindToSigned<DF> di;
    UvTaps<DF> t;
    t.w00 = q15_mul(x.g, y.g);
    t.w10 = q15_mul(x.f, y.g);
    t.w01 = q15_mul(x.g, y.f);
    t.w11 = q15_mul(x.f, y.f);
    t.j0 = x.lower;
    t.l0 = y.lower;
    t.index = hn::Add(hn::Mul(t.l0, hn::Set(di, nx)), t.j0);
    t.step_u = nx > 1 ? 1 : 0;
    t.step_v = ny > 1 ? nx : 0;
    return t;
}

/// The bilinear footprint at continuous texel coordinates (x, y) of an nx x ny image, clamped to its edge.
template <class DF> HWY_INLINE UvTaps<DF> bilinear_taps(DF df, hn::Vec<DF> x, hn::Vec<DF> y, int nx, int ny) {
    return bilinear_taps(df, linear_taps(df, x, nx), linear_taps(df, y, ny), nx, ny);
}

/// The texels at index i (per lane) of `texels` and the ones after them (i + 1).
template <class DU> struct TexelPairs { hn::Vec<DU> first, second; };

/// TexelPairs by one 64-bit gather per pair (half the elements of two 32-bit gathers: a gather's cost grows with its
/// elements), where the target has them; else two gathers. Every i + 1 must lie inside `texels`.
template <class DU>
HWY_INLINE TexelPairs<DU> gather_pairs(DU du, const std::uint32_t* texels, hn::Vec<hn::RebindToSigned<DU>> i) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
    if constexpr (hn::MaxLanes(du) == 16) {
        const auto* base = reinterpret_cast<const long long*>(texels);
        const __m512i lo = _mm512_i32gather_epi64(_mm512_castsi512_si256(i.raw), base, 4);
        const __m512i hi = _mm512_i32gather_epi64(_mm512_extracti64x4_epi64(i.raw, 1), base, 4);
        const __m512i even = _mm512_set_epi32(30, 28, 26, 24, 22, 20, 18, 16, 14, 12, 10, 8, 6, 4, 2, 0);
        const __m512i odd = _mm512_set_epi32(31, 29, 27, 25, 23, 21, 19, 17, 15, 13, 11, 9, 7, 5, 3, 1);
        return {hn::Vec<DU>{_mm512_permutex2var_epi32(lo, even, hi)},
                hn::Vec<DU>{_mm512_permutex2var_epi32(lo, odd, hi)}};
    }
#endif
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
    if constexpr (hn::MaxLanes(du) == 8) {
        const auto* base = reinterpret_cast<const long long*>(texels);
        const __m256 lo = _mm256_castsi256_ps(_mm256_i32gather_epi64(base, _mm256_castsi256_si128(i.raw), 4));
        const __m256 hi = _mm256_castsi256_ps(_mm256_i32gather_epi64(base, _mm256_extracti128_si256(i.raw, 1), 4));
        // Per 128-bit half: lo's two pairs, then hi's; then the halves' 64-bit blocks in lane order.
        auto ordered = [](__m256 v) {
            return _mm256_permute4x64_epi64(_mm256_castps_si256(v), _MM_SHUFFLE(3, 1, 2, 0));
        };
        return {hn::Vec<DU>{ordered(_mm256_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 2, 0)))},
                hn::Vec<DU>{ordered(_mm256_shuffle_ps(lo, hi, _MM_SHUFFLE(3, 1, 3, 1)))}};
    }
#endif
    const hn::RebindToSigned<DU> di;
    return {hn::GatherIndex(du, texels, i), hn::GatherIndex(du, texels, hn::Add(i, hn::Set(di, 1)))};
}

/// Adds the bilinear footprint whose texel (j0, l0) is index i00 (per lane) of `texels`, with Q15 weights w00 .. w11,
/// by gathers; su and sv step to the next column and row.
template <class DF>
HWY_INLINE void add_quad_gathered(DF, const std::uint32_t* texels, hn::Vec<hn::RebindToSigned<DF>> i00, std::int32_t su,
                                  std::int32_t sv, hn::Vec<hn::RebindToUnsigned<DF>> w00,
                                  hn::Vec<hn::RebindToUnsigned<DF>> w10, hn::Vec<hn::RebindToUnsigned<DF>> w01,
                                  hn::Vec<hn::RebindToUnsigned<DF>> w11, RgbaQ15<DF>& acc) {
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const auto i01 = hn::Add(i00, hn::Set(di, sv));
    if (su == 1) { // texel j0 + 1 follows j0 in its row (bilinear_taps keeps j0 <= nu - 2)
        const auto lower = gather_pairs(du, texels, i00), upper = gather_pairs(du, texels, i01);
        acc.add(lower.first, w00);
        acc.add(lower.second, w10);
        acc.add(upper.first, w01);
        acc.add(upper.second, w11);
        return;
    }
    const auto i10 = hn::Add(i00, hn::Set(di, su));
    acc.add(hn::GatherIndex(du, texels, i00), w00);
    acc.add(hn::GatherIndex(du, texels, i10), w10);
    acc.add(hn::GatherIndex(du, texels, i01), w01);
    acc.add(hn::GatherIndex(du, texels, hn::Add(i10, hn::Set(di, sv))), w11);
}

/// Adds the node whose image starts at texel `node_offset` (per lane), with Q15 ST weight w, by gathers.
template <class DF>
HWY_INLINE void add_node_gathered(DF df, const std::uint32_t* texels, const UvTaps<DF>& uv,
                                  hn::Vec<hn::RebindToSigned<DF>> node_offset, hn::Vec<hn::RebindToUnsigned<DF>> w,
                                  RgbaQ15<DF>& acc) {
    add_quad_gathered(df, texels, hn::Add(node_offset, uv.index), uv.step_u, uv.step_v, q15_mul(w, uv.w00),
                      q15_mul(w, uv.w10), q15_mul(w, uv.w01), q15_mul(w, uv.w11), acc);
}

/// Whether vectors may fetch by windows, and how many did (tests and benchmarks read it).
struct WindowUse {
    bool enabled = true;
    /// Every index is monotonic across a vector's lanes, all lanes active (sw's intermediate rows: affine indices), so
    /// the end lanes bound them without a check.
    bool monotone = false;
    /// rt's node sums: the lanes are a patch of 4 x Lanes / 4 film pixels (corners: lanes 0, 3, Lanes - 4,
    /// Lanes - 1) whose UV footprint fits a TexelTile of this many rows (4 or 8), tried where a row's window does not
    /// hold it; 0: a row of lanes. (sw's warp reads its tiles itself.)
    int tile_rows = 0;
    std::int64_t vectors = 0; ///< SIMD vectors that fetched by windows
};

/// Whether vectors of df read narrow windows (TexelRuns) where their columns allow: with 8 lanes or fewer. With 16, a
/// two-register permute (vpermt2d) costs what a one-register one does, and rt measured 15-20 % slower by runs.
template <class DF> constexpr bool narrow_windows(DF) {
    return hn::MaxLanes(DF()) <= 8;
}

/// Two runs of Lanes consecutive texels of one row, the second `step` texels after the first (1, or 0 in a one-column
/// image): a lane's column idx from the first and the next column from the second, one permute each, where a
/// vector's columns j0 span fewer than Lanes texels (UvWindow::narrow).
template <class DU> struct TexelRuns {
    hn::Vec<DU> at, next;

    static HWY_INLINE TexelRuns load(DU du, const std::uint32_t* p, std::int32_t step) {
        return {hn::LoadU(du, p), hn::LoadU(du, p + step)};
    }

    /// Texel idx (0 <= idx < Lanes; an inactive lane's index, which may lie anywhere, is wrapped) in every lane, and
    /// the one after it.
    HWY_INLINE hn::Vec<DU> pick(hn::Vec<hn::RebindToSigned<DU>> idx) const {
        return hn::TableLookupLanes(at, hn::IndicesFromVec(DU(), wrapped(idx)));
    }
    HWY_INLINE hn::Vec<DU> pick_next(hn::Vec<hn::RebindToSigned<DU>> idx) const {
        return hn::TableLookupLanes(next, hn::IndicesFromVec(DU(), wrapped(idx)));
    }

  private:
    static HWY_INLINE hn::Vec<hn::RebindToSigned<DU>> wrapped(hn::Vec<hn::RebindToSigned<DU>> idx) {
        const hn::RebindToSigned<DU> di;
        return hn::And(idx, hn::Set(di, std::int32_t(hn::Lanes(di)) - 1));
    }
};

/// 2 * Lanes consecutive texels of one row, and the texel of each lane's index into them.
template <class DU> struct TexelWindow {
    hn::Vec<DU> lo, hi;

    static HWY_INLINE TexelWindow load(DU du, const std::uint32_t* p) {
        return {hn::LoadU(du, p), hn::LoadU(du, p + hn::Lanes(du))};
    }

    /// Texel idx (0 <= idx < 2 * Lanes) of the window in every lane.
    HWY_INLINE hn::Vec<DU> pick(hn::Vec<hn::RebindToSigned<DU>> idx) const {
        const DU du;
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
        if constexpr (hn::MaxLanes(du) == 16) return hn::Vec<DU>{_mm512_permutex2var_epi32(lo.raw, idx.raw, hi.raw)};
#endif
        const hn::RebindToSigned<DU> di;
        const int n = int(hn::Lanes(du));
        const auto ix = hn::IndicesFromVec(du, hn::And(idx, hn::Set(di, n - 1)));
        return hn::IfThenElse(hn::RebindMask(du, hn::Lt(idx, hn::Set(di, n))), hn::TableLookupLanes(lo, ix),
                              hn::TableLookupLanes(hi, ix));
    }
};

/// Where a vector's UV footprint lies in every node image: one UV row l0 and columns j_lo .. j_lo + 2 * Lanes - 1.
/// Found from the first and last active lanes (the indices are monotonic along a film or intermediate row) and then
/// checked over every active lane, so a vector that does not fit simply takes the gather path.
struct UvWindow {
    std::int32_t offset = 0; ///< l0 * nu + j_lo: the window's first texel within a node image
    std::int32_t j_lo = 0;
    /// l0 * nu + the lanes' lowest column: what the bounds checks decide on, wherever window_start put the window
    /// (its reads end there or before), so that a window's start, which depends on the buffer's address, never
    /// changes the choice between window and gathers (the cubic's folded border weights round differently).
    std::int32_t lowest_offset = 0;
    bool narrow = false; ///< every lane's column j0 lies in the first Lanes of them (TexelRuns)
};

/// Lowest and highest value of some index over a vector's lanes.
struct LaneRange {
    std::int32_t lo = 0, hi = 0;
};

/// Lowest and highest value of v over lanes `first` and `last`.
template <class DI> HWY_INLINE LaneRange end_lanes_range(DI di, hn::Vec<DI> v, std::size_t first, std::size_t last) {
    if (first == 0 && last + 1 == hn::Lanes(di)) { // (a full vector: a move and a permute, not a trip through memory)
        const std::int32_t a = hn::GetLane(v), b = hn::GetLane(hn::Reverse(di, v));
        return {a < b ? a : b, a < b ? b : a};
    }
    HWY_ALIGN std::int32_t lanes[hn::MaxLanes(di)];
    hn::Store(v, di, lanes);
    const std::int32_t a = lanes[first], b = lanes[last];
    return {a < b ? a : b, a < b ? b : a};
}

/// Lowest and highest value of v over the lanes `corners`.
template <class DI> HWY_INLINE LaneRange corner_lanes_range(DI di, hn::Vec<DI> v, const std::size_t (&corners)[4]) {
    HWY_ALIGN std::int32_t lanes[hn::MaxLanes(di)];
    hn::Store(v, di, lanes);
    LaneRange r{lanes[corners[0]], lanes[corners[0]]};
    for (const std::size_t c : corners) {
        r.lo = lanes[c] < r.lo ? lanes[c] : r.lo;
        r.hi = lanes[c] > r.hi ? lanes[c] : r.hi;
    }
    return r;
}

/// Whether every active lane of v lies in [r.lo, r.hi].
template <class DI> HWY_INLINE bool all_within(DI di, hn::Mask<DI> active, hn::Vec<DI> v, LaneRange r) {
    const auto outside = hn::Or(hn::Lt(v, hn::Set(di, r.lo)), hn::Gt(v, hn::Set(di, r.hi)));
    return hn::AllFalse(di, hn::And(outside, active));
}

/// Where every row of a set of images (`image_texels` apart, rows of `row_texels`; 0: one image) starts at the same
/// texel within a vector of n texels (n a power of two), that texel: windows that start n - phase texels past a row's
/// start (mod n) then split no cache line. Else -1.
HWY_INLINE std::int32_t texel_phase(const std::uint32_t* texels, std::int64_t image_texels, std::int32_t row_texels,
                                    std::int32_t n) {
    if (image_texels % n != 0 || row_texels % n != 0) return -1;
    return std::int32_t((reinterpret_cast<std::uintptr_t>(texels) / sizeof(std::uint32_t)) & std::uintptr_t(n - 1));
}

/// The first column of a window of 2n texels that holds columns lo .. last (the highest lane's right neighbour): at a
/// vector boundary (texel_phase) where they still fit from there, else lo.
HWY_INLINE std::int32_t window_start(std::int32_t lo, std::int32_t last, std::int32_t n, std::int32_t phase) {
    if (phase < 0) return lo;
    const std::int32_t aligned = lo - ((lo + phase) & (n - 1));
    return aligned >= 0 && last - aligned < 2 * n ? aligned : lo;
}

/// The window of uv for the active lanes (first and last given), if one row and 2 * Lanes columns hold them all;
/// `phase`: the images' texel_phase (-1: none).
template <class DF>
HWY_INLINE bool find_uv_window(DF df, const UvTaps<DF>& uv, hn::Mask<DF> active_f, std::size_t first, std::size_t last,
                               std::int32_t nu, bool monotone, std::int32_t phase, UvWindow& out) {
    const hn::RebindToSigned<DF> di;
    const auto active = hn::RebindMask(di, active_f);
    const LaneRange rows = end_lanes_range(di, uv.l0, first, last);
    const LaneRange cols = end_lanes_range(di, uv.j0, first, last);
    if (rows.lo != rows.hi || cols.hi + uv.step_u - cols.lo >= std::int32_t(2 * hn::Lanes(df))) return false;
    if (!monotone && (!all_within(di, active, uv.l0, rows) || !all_within(di, active, uv.j0, cols))) return false;
    const std::int32_t n = std::int32_t(hn::Lanes(df));
    out.narrow = narrow_windows(df) && cols.hi - cols.lo < n;
    out.j_lo = out.narrow ? cols.lo : window_start(cols.lo, cols.hi + uv.step_u, n, phase);
    out.offset = rows.lo * nu + out.j_lo;
    out.lowest_offset = rows.lo * nu + cols.lo;
    return true;
}

/// find_uv_window over the active lanes, whose first and last it also returns; false when none is active.
template <class DF>
HWY_INLINE bool find_active_uv_window(DF df, const UvTaps<DF>& uv, hn::Mask<DF> active, std::int32_t nu, bool monotone,
                                      std::int32_t phase, UvWindow& out, std::size_t& first, std::size_t& last) {
    const auto f = hn::FindFirstTrue(df, active);
    if (f < 0) return false;
    first = std::size_t(f);
    last = first + hn::CountTrue(df, active) - 1;
    return find_uv_window(df, uv, active, first, last, nu, monotone, phase, out);
}

/// Adds the bilinear footprint of the window starting at row0 (and row0 + sv for the upper row; su to the next
/// column), the lanes' columns idx0 within it, with Q15 weights w00 .. w11; `Narrow`: the window is narrow
/// (UvWindow::narrow).
template <bool Narrow, class DF>
HWY_INLINE void add_quad_windowed(DF, const std::uint32_t* row0, std::int32_t su, std::int32_t sv,
                                  hn::Vec<hn::RebindToSigned<DF>> idx0, hn::Vec<hn::RebindToUnsigned<DF>> w00,
                                  hn::Vec<hn::RebindToUnsigned<DF>> w10, hn::Vec<hn::RebindToUnsigned<DF>> w01,
                                  hn::Vec<hn::RebindToUnsigned<DF>> w11, RgbaQ15<DF>& acc) {
    const hn::RebindToUnsigned<DF> du;
    if constexpr (Narrow) {
        const auto lower = TexelRuns<decltype(du)>::load(du, row0, su);
        const auto upper = TexelRuns<decltype(du)>::load(du, row0 + sv, su);
        acc.add(lower.pick(idx0), w00);
        acc.add(lower.pick_next(idx0), w10);
        acc.add(upper.pick(idx0), w01);
        acc.add(upper.pick_next(idx0), w11);
    } else {
        const hn::RebindToSigned<DF> di;
        const auto idx1 = hn::Add(idx0, hn::Set(di, su));
        const auto lower = TexelWindow<decltype(du)>::load(du, row0);
        const auto upper = TexelWindow<decltype(du)>::load(du, row0 + sv);
        acc.add(lower.pick(idx0), w00);
        acc.add(lower.pick(idx1), w10);
        acc.add(upper.pick(idx0), w01);
        acc.add(upper.pick(idx1), w11);
    }
}

/// add_quad_windowed where the lanes lie on the samples' columns (`Right` false: w10 and w11 are 0 in every lane) or
/// rows (`Up` false: w01 and w11 are): the texels of weight 0 are not read (such a term adds 0: the same sums).
template <bool Narrow, bool Right, bool Up, class DF>
HWY_INLINE void
add_quad_windowed_on_samples(DF df, const std::uint32_t* row0, std::int32_t su, std::int32_t sv,
                             hn::Vec<hn::RebindToSigned<DF>> idx0, hn::Vec<hn::RebindToUnsigned<DF>> w00,
                             hn::Vec<hn::RebindToUnsigned<DF>> w10, hn::Vec<hn::RebindToUnsigned<DF>> w01,
                             hn::Vec<hn::RebindToUnsigned<DF>> w11, RgbaQ15<DF>& acc) {
    if constexpr (Right && Up) {
        add_quad_windowed<Narrow>(df, row0, su, sv, idx0, w00, w10, w01, w11, acc);
    } else {
        const hn::RebindToUnsigned<DF> du;
        auto add_row = [&](const std::uint32_t* p, hn::Vec<decltype(du)> w_at, hn::Vec<decltype(du)> w_next) {
            if constexpr (Narrow && Right) {
                const auto runs = TexelRuns<decltype(du)>::load(du, p, su);
                acc.add(runs.pick(idx0), w_at);
                acc.add(runs.pick_next(idx0), w_next);
            } else if constexpr (Narrow) {
                const TexelRuns<decltype(du)> runs{hn::LoadU(du, p), hn::Zero(du)}; // (no next run to read)
                acc.add(runs.pick(idx0), w_at);
            } else {
                const auto window = TexelWindow<decltype(du)>::load(du, p);
                acc.add(window.pick(idx0), w_at);
                if constexpr (Right) acc.add(window.pick(hn::Add(idx0, hn::Set(hn::RebindToSigned<DF>(), su))), w_next);
            }
        };
        add_row(row0, w00, w10);
        if constexpr (Up) add_row(row0 + sv, w01, w11);
    }
}

#if HWY_TARGET != HWY_SCALAR
/// `Rows` rows of Lanes / 2 consecutive texels each, `stride` texels apart, in Rows / 2 vectors: texel (row r, column
/// c) is index r * Lanes / 2 + c. For vectors of lanes from a 2D patch of the film, whose footprint climbs across
/// rows (a rolled view), where gathers would fetch each lane's texels.
template <class DU, int Rows> struct TexelTile {
    static_assert(Rows == 4 || Rows == 8);
    hn::Vec<DU> pairs[Rows / 2]; ///< rows 2k and 2k + 1

    static HWY_INLINE TexelTile load(DU du, const std::uint32_t* p, std::int32_t stride) {
        const hn::Half<DU> dh;
        TexelTile t;
        for (int k = 0; k < Rows / 2; ++k)
            t.pairs[k] = hn::Combine(du, hn::LoadU(dh, p + (2 * k + 1) * stride), hn::LoadU(dh, p + 2 * k * stride));
        return t;
    }

    /// Texel idx (0 <= idx < Rows * Lanes / 2) in every lane.
    HWY_INLINE hn::Vec<DU> pick(hn::Vec<hn::RebindToSigned<DU>> idx) const {
        const TexelWindow<DU> first{pairs[0], pairs[1]};
        if constexpr (Rows == 4) {
            return first.pick(idx);
        } else {
            const DU du;
            const hn::RebindToSigned<DU> di;
            const std::int32_t half = std::int32_t(2 * hn::Lanes(du));
            const TexelWindow<DU> second{pairs[2], pairs[3]};
            const auto in_first = hn::RebindMask(du, hn::Lt(idx, hn::Set(di, half)));
            return hn::IfThenElse(in_first, first.pick(idx), second.pick(hn::Sub(idx, hn::Set(di, half))));
        }
    }
};
#endif

/// Where a vector's bilinear footprint lies in a TexelTile of `Rows` rows.
struct UvTile {
    std::int32_t offset = 0; ///< r0 * nx + c0: the tile's first texel
    std::int32_t r0 = 0, c0 = 0;
};

/// The tile of `Rows` rows of uv (an nx x ny image, every lane active), if one holds every lane's four texels.
/// `corners`: lanes whose rows and columns bound the others' where the lanes' coordinates are affine in their position
/// (a patch's corners); every lane is then checked, so a vector that does not fit simply takes the gathers.
template <int Rows, class DF>
HWY_INLINE bool find_uv_tile(DF df, const UvTaps<DF>& uv, std::int32_t nx, std::int32_t ny,
                             const std::size_t (&corners)[4], UvTile& out) {
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const std::int32_t columns = std::int32_t(hn::Lanes(df) / 2);
    if (columns < 4 || uv.step_u != 1 || uv.step_v != nx || nx < columns || ny < Rows) return false;
    const std::int32_t j_lo = corner_lanes_range(di, uv.j0, corners).lo,
                       l_lo = corner_lanes_range(di, uv.l0, corners).lo;
    out.r0 = l_lo < ny - Rows ? l_lo : ny - Rows;
    out.c0 = j_lo < nx - columns ? j_lo : nx - columns;
    // Rows r0 .. r0 + Rows - 1 hold rows l0 and l0 + 1, columns c0 .. c0 + columns - 1 hold j0 and j0 + 1
    // (unsigned: a lane below the corners' least wraps to a large value and fails too).
    const auto dl = hn::BitCast(du, hn::Sub(uv.l0, hn::Set(di, out.r0)));
    const auto dj = hn::BitCast(du, hn::Sub(uv.j0, hn::Set(di, out.c0)));
    const auto outside =
        hn::Or(hn::Gt(dl, hn::Set(du, std::uint32_t(Rows - 2))), hn::Gt(dj, hn::Set(du, std::uint32_t(columns - 2))));
    if (!hn::AllFalse(du, outside)) return false;
    out.offset = out.r0 * nx + out.c0;
    return true;
}

/// Each lane's texel (j0, l0) in its tile (find_uv_tile).
template <class DF>
HWY_INLINE hn::Vec<hn::RebindToSigned<DF>> tile_index(DF df, const UvTaps<DF>& uv, const UvTile& t) {
    const hn::RebindToSigned<DF> di;
    const std::int32_t columns = std::int32_t(hn::Lanes(df) / 2);
    return hn::Add(hn::Mul(hn::Sub(uv.l0, hn::Set(di, t.r0)), hn::Set(di, columns)), hn::Sub(uv.j0, hn::Set(di, t.c0)));
}

#if HWY_TARGET != HWY_SCALAR
/// Adds the bilinear footprint whose texel (j0, l0) is index i00 (tile_index) of the tile of `Rows` rows at `tile`
/// (rows `stride` texels apart), with Q15 weights w00 .. w11.
template <int Rows, class DF>
HWY_INLINE void add_quad_tiled(DF, const std::uint32_t* tile, std::int32_t stride, hn::Vec<hn::RebindToSigned<DF>> i00,
                               hn::Vec<hn::RebindToUnsigned<DF>> w00, hn::Vec<hn::RebindToUnsigned<DF>> w10,
                               hn::Vec<hn::RebindToUnsigned<DF>> w01, hn::Vec<hn::RebindToUnsigned<DF>> w11,
                               RgbaQ15<DF>& acc) {
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const auto t = TexelTile<decltype(du), Rows>::load(du, tile, stride);
    const auto i01 = hn::Add(i00, hn::Set(di, std::int32_t(hn::Lanes(di) / 2))), one = hn::Set(di, 1);
    acc.add(t.pick(i00), w00);
    acc.add(t.pick(hn::Add(i00, one)), w10);
    acc.add(t.pick(i01), w01);
    acc.add(t.pick(hn::Add(i01, one)), w11);
}
#endif

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

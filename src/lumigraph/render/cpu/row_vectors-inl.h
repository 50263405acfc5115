// SPDX-License-Identifier: MIT
// Walking a row of pixels (or texels) in SIMD vectors, tail included, for every kernel. Highway per-target header:
// include it after <hwy/highway.h> in a kernel.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_ROW_VECTORS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_ROW_VECTORS_INL_H_
#undef LUMIGRAPH_RENDER_CPU_ROW_VECTORS_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_ROW_VECTORS_INL_H_
#endif

#include <hwy/highway.h>

#include <algorithm>
#include <array>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Runs body(d, x, dst) over words [x0, x1) of each of the `Planes` rows in `rows`; body computes the Lanes(d) words
/// of positions x, x + 1, ... of every plane and stores those of plane p at dst[p]. Full vectors of df store into the
/// rows; a tail of 4 or more words is one full vector too, stored into buffers and copied, so nothing at or past x1 is
/// written (another thread may own it); a shorter tail goes lane by lane. Lanes past x1 must be safe to compute (the
/// kernels clamp or pin every index). Returns the vectors of df run.
template <std::size_t Planes, class DF, class Body>
HWY_INLINE std::int64_t for_row_vectors_planes(DF df, int x0, int x1, const std::array<std::uint32_t*, Planes>& rows,
                                               Body body) {
    const int n = int(hn::Lanes(df));
    std::int64_t vectors = 0;
    int x = x0;
    auto at = [&](int i) {
        std::array<std::uint32_t*, Planes> dst;
        for (std::size_t p = 0; p < Planes; ++p) dst[p] = rows[p] + i;
        return dst;
    };
    for (; x + n <= x1; x += n, ++vectors) body(df, x, at(x));
    // A tail of 4 or more lanes is left only by vectors wider than 4 (the narrower ones' copy below would read past
    // their one-vector buffer, which GCC warns of in the sanitizer builds).
    if constexpr (hn::MaxLanes(df) > 4) {
        if (x1 - x >= 4) {
            HWY_ALIGN std::uint32_t tail[Planes][hn::MaxLanes(df)];
            std::array<std::uint32_t*, Planes> dst;
            for (std::size_t p = 0; p < Planes; ++p) dst[p] = tail[p];
            body(df, x, dst);
            for (std::size_t p = 0; p < Planes; ++p) std::copy(tail[p], tail[p] + (x1 - x), rows[p] + x);
            return vectors + 1;
        }
    }
    for (; x < x1; ++x) body(hn::CappedTag<float, 1>(), x, at(x));
    return vectors;
}

/// The same for one row: body(d, x, dst) stores the Lanes(d) words of positions x, x + 1, ... at dst.
template <class DF, class Body>
HWY_INLINE std::int64_t for_row_vectors(DF df, int x0, int x1, std::uint32_t* row, Body body) {
    return for_row_vectors_planes<1>(
        df, x0, x1, {row}, [&](auto d, int x, const std::array<std::uint32_t*, 1>& dst) { body(d, x, dst[0]); });
}

#if HWY_TARGET != HWY_SCALAR
/// Stores a patch's words (slab_lanes-inl.h: patch_columns): lanes 4r .. 4r + 3 at row r (rows `stride` words apart
/// from `p`).
template <class DU> HWY_INLINE void store_patch(DU du, hn::Vec<DU> v, std::uint32_t* p, std::size_t stride) {
    if constexpr (hn::MaxLanes(du) <= 4) {
        hn::StoreU(v, du, p);
    } else {
        const hn::Half<DU> dh; // lanes 0 .. Lanes / 2 - 1: the first half of the rows
        store_patch(dh, hn::LowerHalf(dh, v), p, stride);
        store_patch(dh, hn::UpperHalf(dh, v), p + stride * (hn::Lanes(du) / 8), stride);
    }
}
#else
template <class DU> HWY_INLINE void store_patch(DU, hn::Vec<DU>, std::uint32_t*, std::size_t) {} // (no patches)
#endif

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

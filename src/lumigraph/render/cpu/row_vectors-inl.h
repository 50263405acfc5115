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
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Runs body(d, x, dst) over words [x0, x1) of `row`; body computes the Lanes(d) words of positions x, x + 1, ... and
/// stores them at dst. Full vectors of df store into the row; a tail of 4 or more words is one full vector too, stored
/// into a buffer and copied, so nothing at or past x1 is written (another thread may own it); a shorter tail goes lane
/// by lane. Lanes past x1 must be safe to compute (the kernels clamp or pin every index). Returns the vectors of df
/// run.
template <class DF, class Body>
HWY_INLINE std::int64_t for_row_vectors(DF df, int x0, int x1, std::uint32_t* row, Body body) {
    const int n = int(hn::Lanes(df));
    std::int64_t vectors = 0;
    int x = x0;
    for (; x + n <= x1; x += n, ++vectors) body(df, x, row + x);
    if (x1 - x >= 4) {
        HWY_ALIGN std::uint32_t tail[hn::MaxLanes(df)];
        body(df, x, tail);
        std::copy(tail, tail + (x1 - x), row + x);
        return vectors + 1;
    }
    for (; x < x1; ++x) body(hn::CappedTag<float, 1>(), x, row + x);
    return vectors;
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

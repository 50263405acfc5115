// SPDX-License-Identifier: MIT
// sw's separable warp: for a one-slab view whose film rows run along the slab's s axis (the rays' y and z components
// constant along a row, as for any view square to the slab) the warp factors into a blend of two intermediate rows
// and then of two columns per pixel. Coverage is intersect()'s bit for bit: the same operations on the same values.
// Highway per-target header, included by sw_kernel.cpp only.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_SW_SEPARABLE_WARP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_SW_SEPARABLE_WARP_INL_H_
#undef LUMIGRAPH_RENDER_CPU_SW_SEPARABLE_WARP_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_SW_SEPARABLE_WARP_INL_H_
#endif

#include <hwy/highway.h>

#include "lumigraph/core/cache_aligned.h"
#include "lumigraph/render/cpu/row_vectors-inl.h"
#include "lumigraph/render/cpu/slab_lanes-inl.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/cpu/texel_sums-inl.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace sw {

/// Widest span of intermediate columns one block row blends; a wider one takes the general warp.
constexpr int separable_max_columns = 1024;
/// Film columns per call: the warp's block width.
constexpr int separable_max_pixels = sw_film_block_width;
/// Table entries: a row's tail is computed as one full vector (row_vectors-inl.h).
constexpr int separable_table_size = separable_max_pixels + 16;
static_assert(hn::MaxLanes(hn::ScalableTag<float>()) <= 16);

/// The stored-column offset (SwSlabSetup::column_offset or row_offset) of the constant basis's node at `x` (sigma or
/// tau in [0, nodes - 1], as the slab rule leaves covered lanes), as a float.
template <class DF>
HWY_INLINE hn::Vec<DF> piece_offset(DF df, hn::Vec<DF> x, const std::vector<std::int32_t>& offsets) {
    const hn::RebindToSigned<DF> di;
    const int last = int(offsets.size()) - 1;
    const auto node = hn::ConvertTo(di, hn::Min(hn::Floor(hn::Add(x, hn::Set(df, 0.5f))), hn::Set(df, float(last))));
    return hn::ConvertTo(df, hn::GatherIndex(di, offsets.data(), hn::Max(node, hn::Zero(di))));
}

/// Stores film pixels v at dst: whole cache lines past the caches (nothing here reads them again).
template <class DU> HWY_INLINE void store_film(DU du, hn::Vec<DU> v, std::uint32_t* dst) {
    if constexpr (hn::MaxLanes(du) * 4 == cache_line_bytes) {
        if (reinterpret_cast<std::uintptr_t>(dst) % cache_line_bytes == 0) return hn::Stream(v, du, dst);
    }
    hn::StoreU(v, du, dst);
}

/// What each film column of a block needs: its left intermediate column (minus `c_lo`), the Q15 weights of that
/// column and the next, and whether the s half of the slab rule covers it. The same for every row when the film is
/// parallel to the slab planes (the rays' x and z do not change along a film column either).
struct SeparableColumns {
    alignas(64) std::int32_t left[separable_table_size];
    alignas(64) std::uint32_t w_left[separable_table_size], w_right[separable_table_size];
    alignas(64) std::uint32_t covered[separable_table_size]; ///< all ones or zero
    int c_lo = 0, columns = 0;                               ///< intermediate columns [c_lo, c_lo + columns)
};

/// What is constant along one film row.
struct SeparableRow {
    bool covered = false; ///< the t half of the slab rule (R.z < 0, tau and nu in range)
    float inv_rz = 0;     ///< 1 / R.z
    const std::uint32_t* lower = nullptr;
    const std::uint32_t* upper = nullptr;   ///< the intermediate rows the row's pixels blend
    std::uint32_t w_lower = 0, w_upper = 0; ///< their Q15 weights
};

/// Whether frame f's warp factors (see the top), for film columns [x0, x1).
inline bool separable_warp_applies(const SwFrame& f, int x0, int x1) {
    if (f.rt.slabs.size() != 1 || !f.rt.slabs[0].eye_can_see || f.slabs[0].width < 2) return false;
    const SlabRaySetup& s = f.rt.slabs[0];
    return s.dx[1] == 0.0f && s.dx[2] == 0.0f && x1 - x0 <= separable_max_pixels;
}

/// Row y's constants, by the vector code on one lane: the very values intersect() computes in every lane.
HWY_INLINE SeparableRow separable_row(const SwFrame& f, float y) {
    const SlabRaySetup& s = f.rt.slabs[0];
    const SwSlabSetup& w = f.slabs[0];
    const hn::CappedTag<float, 1> d1;
    const auto rz = film_ray(d1, s, hn::Zero(d1), y, 2);
    const auto inv = hn::Div(hn::Set(d1, 1.0f), rz);
    const auto p = hn::Mul(film_ray(d1, s, hn::Zero(d1), y, 1), inv);
    const auto tau = hn::MulAdd(hn::Set(d1, s.tau_b), p, hn::Set(d1, s.tau_a));
    const auto nu = hn::MulAdd(hn::Set(d1, s.nu_b), p, hn::Set(d1, s.nu_a));
    SeparableRow r;
    r.covered = !hn::AllFalse(d1, covers_along_t(d1, s, rz, tau, nu));
    r.inv_rz = hn::GetLane(inv);
    auto gy = hn::MulAdd(p, hn::Set(d1, w.gy_b), hn::Set(d1, w.gy_a)); // as sample() computes the row
    if (!w.row_offset.empty()) gy = hn::Add(gy, piece_offset(d1, tau, w.row_offset));
    gy = hn::Min(hn::Max(gy, hn::Zero(d1)), hn::Set(d1, float(w.height - 1)));
    const auto row0 = hn::Min(hn::Floor(gy), hn::Set(d1, float(w.height > 1 ? w.height - 2 : 0)));
    const hn::RebindToUnsigned<decltype(d1)> du1;
    r.w_upper = hn::GetLane(q15(d1, hn::Sub(gy, row0)));
    r.w_lower = hn::GetLane(q15_complement(hn::Set(du1, r.w_upper)));
    r.lower = w.pixels + std::size_t(hn::GetLane(row0)) * std::size_t(w.width);
    r.upper = r.lower + (w.height > 1 ? w.width : 0);
    return r;
}

/// Fills c for film columns [x0, x1) of row y (whose 1/R.z is inv_rz); false when they span too many intermediate
/// columns.
template <class DF>
HWY_INLINE bool separable_columns(DF df, const SwFrame& f, int x0, int x1, float y, float inv_rz, SeparableColumns& c) {
    const SlabRaySetup& s = f.rt.slabs[0];
    const SwSlabSetup& w = f.slabs[0];
    auto fill = [&](auto d, int x) {
        using D = decltype(d);
        const hn::RebindToSigned<D> di;
        const hn::RebindToUnsigned<D> du;
        const auto xf = hn::Add(hn::Iota(d, 0.0f), hn::Set(d, float(x)));
        const auto q = hn::Mul(film_ray(d, s, xf, y, 0), hn::Set(d, inv_rz));
        const auto sigma = hn::MulAdd(hn::Set(d, s.sigma_b), q, hn::Set(d, s.sigma_a));
        const auto mu = hn::MulAdd(hn::Set(d, s.mu_b), q, hn::Set(d, s.mu_a));
        // As sample() and bilinear_taps() compute the intermediate column.
        auto gx = hn::MulAdd(q, hn::Set(d, w.gx_b), hn::Set(d, w.gx_a));
        if (!w.column_offset.empty()) gx = hn::Add(gx, piece_offset(d, sigma, w.column_offset));
        gx = hn::Min(hn::Max(gx, hn::Zero(d)), hn::Set(d, float(w.width - 1)));
        const auto left = hn::Min(hn::Floor(gx), hn::Set(d, float(w.width - 2)));
        const auto wr = q15(d, hn::Sub(gx, left));
        const std::size_t i = std::size_t(x - x0);
        hn::StoreU(hn::ConvertTo(di, left), di, c.left + i);
        hn::StoreU(wr, du, c.w_right + i);
        hn::StoreU(q15_complement(wr), du, c.w_left + i);
        hn::StoreU(hn::VecFromMask(du, hn::RebindMask(du, covers_along_s(d, s, sigma, mu))), du, c.covered + i);
    };
    const int n = int(hn::Lanes(df));
    for (int x = x0; x < x1; x += n) fill(df, x); // whole vectors: the tail's lanes past x1 too
    // The left column is monotonic in x: the ends bound it. Entries past x1 repeat the last one, uncovered.
    const int last = x1 - 1 - x0;
    c.c_lo = std::min(c.left[0], c.left[last]);
    c.columns = std::max(c.left[0], c.left[last]) + 2 - c.c_lo;
    if (c.columns > separable_max_columns) return false;
    for (int i = 0; i <= last; ++i) c.left[i] -= c.c_lo;
    for (int i = last + 1; i < separable_table_size; ++i) {
        c.left[i] = c.left[last];
        c.w_left[i] = c.w_right[i] = c.covered[i] = 0;
    }
    return true;
}

/// Film pixels [x0, x1) of a row whose t half of the slab rule holds; returns the vectors of df run.
template <class DF>
HWY_INLINE std::int64_t warp_row_separable(DF df, const SwFrame& f, const SeparableRow& row, const SeparableColumns& c,
                                           int x0, int x1, std::uint32_t* out, WindowUse& windows) {
    // The two intermediate rows blended, per column: (R, B) and (G, A) sums as RgbaQ15 keeps them.
    constexpr std::size_t pad = 2 * hn::MaxLanes(df);
    alignas(64) std::uint32_t rb[separable_max_columns + pad], ga[separable_max_columns + pad];
    std::fill(rb + c.columns, rb + c.columns + pad, 0u); // windows read past the last column
    std::fill(ga + c.columns, ga + c.columns + pad, 0u);
    const int n = int(hn::Lanes(df));
    auto blend = [&](auto d, int i) {
        const hn::RebindToUnsigned<decltype(d)> dun;
        const auto wl = hn::Set(dun, row.w_lower), wu = hn::Set(dun, row.w_upper);
        const auto t0 = hn::LoadU(dun, row.lower + c.c_lo + i), t1 = hn::LoadU(dun, row.upper + c.c_lo + i);
        hn::StoreU(hn::Add(q15_mul(RgbaQ15<decltype(d)>::rb_of(t0), wl), q15_mul(RgbaQ15<decltype(d)>::rb_of(t1), wu)),
                   dun, rb + i);
        hn::StoreU(hn::Add(q15_mul(RgbaQ15<decltype(d)>::ga_of(t0), wl), q15_mul(RgbaQ15<decltype(d)>::ga_of(t1), wu)),
                   dun, ga + i);
    };
    int i = 0;
    for (; i + n <= c.columns; i += n) blend(df, i);
    for (; i < c.columns; ++i) blend(hn::CappedTag<float, 1>(), i);

    // Each pixel: two blended columns.
    auto pixels = [&](auto d, int x, std::uint32_t* dst) {
        using D = decltype(d);
        const hn::RebindToUnsigned<D> dun;
        const hn::RebindToSigned<D> din;
        const std::size_t k = std::size_t(x - x0);
        const auto bg = hn::Set(dun, f.rt.background);
        const auto covered = hn::Ne(hn::LoadU(dun, c.covered + k), hn::Zero(dun));
        if (hn::AllFalse(dun, covered)) {
            hn::StoreU(bg, dun, dst);
            return;
        }
        const auto i0 = hn::LoadU(din, c.left + k), wl = hn::LoadU(dun, c.w_left + k),
                   wr = hn::LoadU(dun, c.w_right + k);
        RgbaQ15<D> acc(d);
        bool windowed = false;
        if constexpr (hn::MaxLanes(d) >= 4) {
            const int nl = int(hn::Lanes(d));
            const std::int32_t a = c.left[k], b = c.left[k + std::size_t(nl) - 1];
            const std::int32_t lo = std::min(a, b), hi = std::max(a, b);
            const auto idx0 = hn::Sub(i0, hn::Set(din, lo));
            if (narrow_windows(d) && hi - lo < nl) { // (magnified: one vector holds the lanes' left columns)
                const auto rbw = TexelRuns<decltype(dun)>::load(dun, rb + lo, 1);
                const auto gaw = TexelRuns<decltype(dun)>::load(dun, ga + lo, 1);
                acc.rb = hn::Add(q15_mul(rbw.pick(idx0), wl), q15_mul(rbw.pick_next(idx0), wr));
                acc.ga = hn::Add(q15_mul(gaw.pick(idx0), wl), q15_mul(gaw.pick_next(idx0), wr));
                windowed = true;
            } else if (hi + 1 - lo < 2 * nl) {
                const auto idx1 = hn::Add(idx0, hn::Set(din, 1));
                const auto rbw = TexelWindow<decltype(dun)>::load(dun, rb + lo);
                const auto gaw = TexelWindow<decltype(dun)>::load(dun, ga + lo);
                acc.rb = hn::Add(q15_mul(rbw.pick(idx0), wl), q15_mul(rbw.pick(idx1), wr));
                acc.ga = hn::Add(q15_mul(gaw.pick(idx0), wl), q15_mul(gaw.pick(idx1), wr));
                windowed = true;
            }
            if (windowed) ++windows.vectors;
        }
        if (!windowed) {
            const auto i1 = hn::Add(i0, hn::Set(din, 1));
            acc.rb = hn::Add(q15_mul(hn::GatherIndex(dun, rb, i0), wl), q15_mul(hn::GatherIndex(dun, rb, i1), wr));
            acc.ga = hn::Add(q15_mul(hn::GatherIndex(dun, ga, i0), wl), q15_mul(hn::GatherIndex(dun, ga, i1), wr));
        }
        store_film(dun, hn::IfThenElse(covered, acc.pack(), bg), dst);
    };
    return for_row_vectors(df, x0, x1, out, pixels);
}

/// Film block [x0, x1) x [y0, y1) by the separable warp where it applies (separable_warp_applies), row by row;
/// `general_row(y)` warps a row it cannot take (and counts its covered pixels itself). Returns the vectors of df run
/// and adds the covered pixels of the rows it warps to `covered`.
template <class DF, class GeneralRow>
HWY_INLINE std::int64_t warp_block_separable(DF df, const SwFrame& f, int x0, int x1, int y0, int y1,
                                             std::uint32_t* out, WindowUse& windows, std::int64_t& covered,
                                             GeneralRow general_row) {
    const SlabRaySetup& s = f.rt.slabs[0];
    // Film parallel to the slab planes: the columns' rays, hence their tables, do not change from row to row.
    const bool parallel = s.dy[0] == 0.0f && s.dy[2] == 0.0f;
    SeparableColumns c;
    bool columns_ok = false;
    std::int64_t vectors = 0;
    std::int64_t columns_covered = 0; // covered entries of the table c, counted when it is built
    auto build_columns = [&](float y, float inv_rz) {
        columns_ok = separable_columns(df, f, x0, x1, y, inv_rz, c);
        columns_covered = std::count_if(c.covered, c.covered + (x1 - x0), [](std::uint32_t m) { return m != 0; });
    };
    if (parallel) build_columns(float(y0), separable_row(f, float(y0)).inv_rz);
    for (int y = y0; y < y1; ++y) {
        std::uint32_t* row_out = out + std::size_t(y) * std::size_t(f.rt.width);
        const SeparableRow row = separable_row(f, float(y));
        if (!row.covered) {
            std::fill(row_out + x0, row_out + x1, f.rt.background);
            continue;
        }
        if (!parallel) build_columns(float(y), row.inv_rz);
        if (columns_ok) {
            vectors += warp_row_separable(df, f, row, c, x0, x1, row_out, windows);
            covered += columns_covered;
        } else {
            general_row(y);
        }
    }
    return vectors;
}

} // namespace sw
} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

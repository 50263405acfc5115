// SPDX-License-Identifier: MIT
// A vector's reconstruction where its lanes' sigma and mu are the same in every row of a block, as tau and nu are the
// same along each row: sw's intermediate always, rt's film where it is parallel to the slab planes and unrolled (the
// paper's benchmark view, and every eye moved parallel to the slab without turning). The vector's ST axis along s,
// its UV columns and weights and its window's columns are then found once per column of vectors (ColumnTaps), and
// each row adds its t and v parts (RowTaps) and the node sums: the very operations of bilinear_taps and
// add_nodes_windowed, so the same bits. Highway per-target header: include it after <hwy/highway.h> in a kernel.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_COLUMN_TAPS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_COLUMN_TAPS_INL_H_
#undef LUMIGRAPH_RENDER_CPU_COLUMN_TAPS_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_COLUMN_TAPS_INL_H_
#endif

#include <hwy/highway.h>

#include "lumigraph/render/cpu/basis_lanes-inl.h"
#include "lumigraph/render/cpu/node_sums-inl.h"
#include "lumigraph/render/cpu/texel_sums-inl.h"

#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Columns of vectors a block keeps (ColumnTaps): a 64-texel block's with 4 lanes or more.
constexpr int max_column_taps = 16;

/// The column part of a vector whose lanes `covered` have ST index sigma and UV index mu along s and u (uncovered
/// lanes pinned to 0) and, where the lanes fit add_nodes_windowed's window as far as their columns tell, what it
/// needs of them. `monotone`: WindowUse::monotone.
template <Basis B, class DF> struct ColumnTaps {
    using DU = hn::RebindToUnsigned<DF>;
    static constexpr int most = StAxis<B, DF>::taps + 2; // (add_nodes_windowed's bound)

    hn::Mask<DF> covered;                 ///< the lanes some row may cover (a row covered along t covers them all)
    bool any = false;                     ///< some lane is covered
    bool fits = false;                    ///< the window holds the lanes' columns and ST nodes
    bool narrow = false;                  ///< UvWindow::narrow
    bool on_samples = false;              ///< every lane on a UV sample's column (u.f 0: sw's texels at 1 per sample)
    LaneRange nodes;                      ///< the lanes' ST nodes along s
    std::int32_t j_lo = 0;                ///< the window's first UV column
    std::int32_t j_lowest = 0;            ///< the lanes' lowest UV column (UvWindow::lowest_offset)
    hn::Vec<hn::RebindToSigned<DF>> idx0; ///< each lane's column j0 in the window
    LinearTaps<DF> u;                     ///< the lanes' UV columns
    hn::Vec<DU> weights[most];            ///< sa.weight_of(nodes.lo .. nodes.hi)

    ColumnTaps() = default;
    ColumnTaps(DF df, const SlabRaySetup& s, hn::Vec<DF> sigma, hn::Vec<DF> mu, hn::Mask<DF> lanes, bool monotone)
        : covered(lanes) {
        const hn::RebindToSigned<DF> di;
        const auto first = hn::FindFirstTrue(df, covered);
        if (first < 0) return;
        any = true;
        u = linear_taps(df, mu, s.nu);
        const StAxis<B, DF> sa(df, sigma, s.ns);
        // find_uv_window's and add_nodes_windowed's conditions on the columns.
        const std::size_t f = std::size_t(first), last = f + hn::CountTrue(df, covered) - 1;
        const auto act = hn::RebindMask(di, covered);
        const LaneRange js = end_lanes_range(di, u.lower, f, last);
        nodes = {end_lanes_range(di, sa.lowest(), f, last).lo, end_lanes_range(di, sa.highest(), f, last).hi};
        fits = js.hi + (s.nu > 1 ? 1 : 0) - js.lo < std::int32_t(2 * hn::Lanes(df)) && nodes.hi - nodes.lo < most &&
               nodes.lo >= 0 &&
               (monotone || (all_within(di, act, u.lower, js) && all_within(di, act, sa.lowest(), nodes) &&
                             all_within(di, act, sa.highest(), nodes)));
        if (!fits) return;
        const std::int32_t n = std::int32_t(hn::Lanes(df));
        narrow = narrow_windows(df) && js.hi - js.lo < n;
        const std::int32_t phase = s.node_base ? -1 : texel_phase(s.texels, s.node_texels, s.nu, n);
        j_lo = narrow ? js.lo : window_start(js.lo, js.hi + (s.nu > 1 ? 1 : 0), n, phase);
        j_lowest = js.lo;
        idx0 = hn::Sub(u.lower, hn::Set(di, j_lo));
        on_samples = hn::AllTrue(di, hn::Eq(hn::BitCast(di, u.f), hn::Zero(di)));
        for (int i = nodes.lo; i <= nodes.hi; ++i) weights[i - nodes.lo] = sa.weight_of(i);
    }
};

/// The row part of a row's vectors: whether the slab covers the row along t, and its UV row and weights at UV index
/// nu (every lane's).
template <class DF> struct RowTaps {
    bool covered = false;
    bool on_samples = false; ///< the row on a UV sample's row (v.f 0)
    std::int32_t l0 = 0;
    LinearTaps<DF> v;

    RowTaps() = default;
    RowTaps(DF df, const SlabRaySetup& s, hn::Vec<DF> nu, bool along_t)
        : covered(along_t), v(linear_taps(df, nu, s.nv)) {
        l0 = hn::GetLane(v.lower);
        on_samples = hn::GetLane(v.f) == 0;
    }
};

/// The node sums of add_column_nodes: every node of rows `rows` and of the column's nodes, from the window at
/// `offset` in each node image, by add_quad_windowed_on_samples<Narrow, Right, Up>. (A function, not a lambda: always
/// inlined, which GCC did not do with its lambda of several variants, and rt's loop ran 8 % slower.)
template <bool Narrow, bool Right, bool Up, Basis B, class DF>
HWY_INLINE void add_column_quads(DF df, const SlabRaySetup& s, const ColumnTaps<B, DF>& c,
                                 const UniformRows<B, DF>& rows_t, std::int32_t offset,
                                 const hn::Vec<hn::RebindToUnsigned<DF>> (&w)[4], RgbaQ15<DF>& acc) {
    const std::int32_t su = s.nu > 1 ? 1 : 0, sv = s.nv > 1 ? s.nu : 0;
    for (int k = rows_t.nodes.lo; k <= rows_t.nodes.hi; ++k) {
        const auto wt = rows_t.weight(k);
        for (int i = c.nodes.lo; i <= c.nodes.hi; ++i) {
            if (s.owned && !s.owned[std::size_t(k) * std::size_t(s.ns) + std::size_t(i)]) continue;
            const std::uint32_t* row0 = s.texels + node_texel_offset(s, i, k) + std::size_t(offset);
            const auto wn = q15_mul(c.weights[i - c.nodes.lo], wt);
            add_quad_windowed_on_samples<Narrow, Right, Up>(df, row0, su, sv, c.idx0, q15_mul(wn, w[0]),
                                                            q15_mul(wn, w[1]), q15_mul(wn, w[2]), q15_mul(wn, w[3]),
                                                            acc);
        }
    }
}

/// add_nodes_windowed for the covered lanes of column c in row r (its t axis `rows_t`): the same decision and the same
/// sums. False (nothing added) where they do not fit the window. `SkipZeroTaps`: columns and rows on the UV samples
/// skip the texels of weight 0 (sw's intermediate, whose texels sit on them; rt's film pixels seldom do).
template <Basis B, bool SkipZeroTaps, class DF>
HWY_INLINE bool add_column_nodes(DF df, const SlabRaySetup& s, const ColumnTaps<B, DF>& c, const RowTaps<DF>& r,
                                 const UniformRows<B, DF>& rows_t, RgbaQ15<DF>& acc) {
    const LaneRange rows = rows_t.nodes;
    if (!c.fits || rows.hi - rows.lo >= ColumnTaps<B, DF>::most || rows.lo < 0) return false;
    const std::int32_t sv = s.nv > 1 ? s.nu : 0;
    const std::int32_t offset = r.l0 * s.nu + c.j_lo;
    const std::int64_t last_texel = (std::int64_t(rows.hi) * s.ns + c.nodes.hi) * s.node_texels + r.l0 * s.nu +
                                    c.j_lowest + sv + 2 * std::int64_t(hn::Lanes(df));
    if (last_texel > std::int64_t(s.ns) * s.nt * s.node_texels) return false;
    // w00, w10, w01, w11
    const hn::Vec<hn::RebindToUnsigned<DF>> w[4] = {q15_mul(c.u.g, r.v.g), q15_mul(c.u.f, r.v.g), q15_mul(c.u.g, r.v.f),
                                                    q15_mul(c.u.f, r.v.f)};
    constexpr bool narrow_ok = narrow_windows(df);
    if constexpr (SkipZeroTaps) {
        if (c.on_samples && r.on_samples) {
            if (narrow_ok && c.narrow)
                add_column_quads<narrow_ok, false, false>(df, s, c, rows_t, offset, w, acc);
            else
                add_column_quads<false, false, false>(df, s, c, rows_t, offset, w, acc);
            return true;
        }
        if (c.on_samples || r.on_samples) {
            if (narrow_ok && c.narrow) {
                if (c.on_samples)
                    add_column_quads<narrow_ok, false, true>(df, s, c, rows_t, offset, w, acc);
                else
                    add_column_quads<narrow_ok, true, false>(df, s, c, rows_t, offset, w, acc);
            } else {
                if (c.on_samples)
                    add_column_quads<false, false, true>(df, s, c, rows_t, offset, w, acc);
                else
                    add_column_quads<false, true, false>(df, s, c, rows_t, offset, w, acc);
            }
            return true;
        }
    }
    if (narrow_ok && c.narrow)
        add_column_quads<narrow_ok, true, true>(df, s, c, rows_t, offset, w, acc);
    else
        add_column_quads<false, true, true>(df, s, c, rows_t, offset, w, acc);
    return true;
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

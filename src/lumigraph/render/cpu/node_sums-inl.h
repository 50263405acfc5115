// SPDX-License-Identifier: MIT
// A vector's reconstruction from one slab, shared by the rt and sw kernels: the weighted sum over the ST nodes its
// lanes weight, by windows when the lanes' nodes and UV footprint stay close together (separable bases), else by
// gathers, the same bits either way. Highway per-target header: include it after <hwy/highway.h> in a kernel.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_NODE_SUMS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_NODE_SUMS_INL_H_
#undef LUMIGRAPH_RENDER_CPU_NODE_SUMS_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_NODE_SUMS_INL_H_
#endif

#include <hwy/highway.h>

#include "lumigraph/render/cpu/basis_lanes-inl.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/slab_lanes-inl.h"
#include "lumigraph/render/cpu/texel_sums-inl.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// The t axis as each lane sees it (rt: tau varies along a film row in general).
template <Basis B, class DF> struct LaneRows {
    using DI = hn::RebindToSigned<DF>;
    const StAxis<B, DF>& along_t;

    const StAxis<B, DF>& axis() const { return along_t; }
    /// Lowest and highest node over the lanes, from the first and last active lane.
    HWY_INLINE LaneRange range(std::size_t first, std::size_t last) const {
        const DI di;
        return {end_lanes_range(di, along_t.lowest(), first, last).lo,
                end_lanes_range(di, along_t.highest(), first, last).hi};
    }
    /// Whether every active lane's nodes lie in r.
    HWY_INLINE bool within(hn::Mask<DI> active, LaneRange r) const {
        const DI di;
        return all_within(di, active, along_t.lowest(), r) && all_within(di, active, along_t.highest(), r);
    }
    HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> weight(int k) const { return along_t.weight_of(k); }
};

/// The t axis shared by every lane (sw: tau is constant along an intermediate row), evaluated once per row.
template <Basis B, class DF> struct UniformRows {
    using DI = hn::RebindToSigned<DF>;
    StAxis<B, DF> along_t;
    LaneRange nodes;
    hn::Vec<hn::RebindToUnsigned<DF>> weights[StAxis<B, DF>::taps]; ///< of nodes nodes.lo .. nodes.hi

    UniformRows(DF df, float tau, int nt) : along_t(df, hn::Set(df, tau), nt) {
        nodes = {hn::GetLane(along_t.lowest()), hn::GetLane(along_t.highest())};
        for (int k = nodes.lo; k <= nodes.hi; ++k) weights[k - nodes.lo] = along_t.weight_of(k);
    }
    const StAxis<B, DF>& axis() const { return along_t; }
    HWY_INLINE LaneRange range(std::size_t, std::size_t) const { return nodes; }
    HWY_INLINE bool within(hn::Mask<DI>, LaneRange) const { return true; }
    HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> weight(int k) const { return weights[k - nodes.lo]; }
};

/// Texel offsets of the node images with indices `node` (k * ns + i) per lane: dense slabs n * node_texels, share
/// slabs (Slab::share) from their table, the index clamped to the grid (a lane the kernels pinned elsewhere stays
/// inside the table).
template <class DI> HWY_INLINE hn::Vec<DI> node_texel_offsets(DI di, const SlabRaySetup& s, hn::Vec<DI> node) {
    if (s.node_base)
        return hn::GatherIndex(di, s.node_base,
                               hn::Min(hn::Max(node, hn::Zero(di)), hn::Set(di, std::int32_t(s.ns * s.nt - 1))));
    return hn::Mul(node, hn::Set(di, s.node_texels));
}

/// The same for one node.
HWY_INLINE std::size_t node_texel_offset(const SlabRaySetup& s, int i, int k) {
    const std::size_t n = std::size_t(k) * std::size_t(s.ns) + std::size_t(i);
    return s.node_base ? std::size_t(s.node_base[std::min(n, std::size_t(s.ns) * std::size_t(s.nt) - 1)])
                       : n * std::size_t(s.node_texels);
}

/// add_node_gathered, skipped where every active lane's node is not this share's (it reads the zero image: adding
/// it changes no bit), so a rank's gathers fall with its share of the nodes.
template <class DF>
HWY_INLINE void add_node_gathered_if_held(DF df, const SlabRaySetup& s, const UvTaps<DF>& uv,
                                          hn::Mask<hn::RebindToSigned<DF>> active,
                                          hn::Vec<hn::RebindToSigned<DF>> node_offset,
                                          hn::Vec<hn::RebindToUnsigned<DF>> w, RgbaQ15<DF>& acc) {
    const hn::RebindToSigned<DF> di;
    if (s.zero_texel >= 0 && hn::AllTrue(di, hn::Or(hn::Eq(node_offset, hn::Set(di, s.zero_texel)), hn::Not(active))))
        return;
    add_node_gathered(df, s.texels, uv, node_offset, w, acc);
}

/// The node sums of add_nodes_windowed: nodes rows x cols, each from its image's window at `offset` (the lanes'
/// columns idx0 in it). A function, not a lambda: always inlined (column_taps-inl.h: add_column_quads).
template <bool Narrow, Basis B, class DF, class Rows>
HWY_INLINE void add_window_quads(DF df, const SlabRaySetup& s, const StAxis<B, DF>& sa, const Rows& rows_t,
                                 const UvTaps<DF>& uv, LaneRange rows, LaneRange cols, std::int32_t offset,
                                 hn::Vec<hn::RebindToSigned<DF>> idx0, RgbaQ15<DF>& acc) {
    for (int k = rows.lo; k <= rows.hi; ++k) {
        const auto wt = rows_t.weight(k);
        for (int i = cols.lo; i <= cols.hi; ++i) {
            if (s.owned && !s.owned[std::size_t(k) * std::size_t(s.ns) + std::size_t(i)]) continue;
            const std::uint32_t* row0 = s.texels + node_texel_offset(s, i, k) + std::size_t(offset);
            const auto wn = q15_mul(sa.weight_of(i), wt);
            add_quad_windowed<Narrow>(df, row0, uv.step_u, uv.step_v, idx0, q15_mul(wn, uv.w00), q15_mul(wn, uv.w10),
                                      q15_mul(wn, uv.w01), q15_mul(wn, uv.w11), acc);
        }
    }
}

/// The window path for a separable basis: every node that any active lane weights, each read from one window per UV
/// row. False (nothing added) when the lanes' nodes or UV footprint spread too far for it to pay. `rows` is LaneRows
/// or UniformRows.
template <Basis B, class DF, class Rows>
HWY_INLINE bool add_nodes_windowed(DF df, const SlabRaySetup& s, const StAxis<B, DF>& sa, const Rows& rows_t,
                                   const UvTaps<DF>& uv, hn::Mask<DF> active, bool monotone, RgbaQ15<DF>& acc) {
    const hn::RebindToSigned<DF> di;
    UvWindow win;
    std::size_t f = 0, last = 0;
    const std::int32_t phase =
        s.node_base ? -1 : texel_phase(s.texels, s.node_texels, s.nu, std::int32_t(hn::Lanes(df)));
    if (!find_active_uv_window(df, uv, active, s.nu, monotone, phase, win, f, last)) return false;
    const LaneRange cols{end_lanes_range(di, sa.lowest(), f, last).lo, end_lanes_range(di, sa.highest(), f, last).hi};
    const LaneRange rows = rows_t.range(f, last);
    constexpr int most = StAxis<B, DF>::taps + 2; // up to two cell boundaries inside the vector
    if (cols.hi - cols.lo >= most || rows.hi - rows.lo >= most || cols.lo < 0 || rows.lo < 0) return false;
    const auto act = hn::RebindMask(di, active);
    if (!monotone && (!all_within(di, act, sa.lowest(), cols) || !all_within(di, act, sa.highest(), cols) ||
                      !rows_t.within(act, rows)))
        return false;
    const std::int64_t last_texel = (std::int64_t(rows.hi) * s.ns + cols.hi) * s.node_texels + win.lowest_offset +
                                    uv.step_v + 2 * std::int64_t(hn::Lanes(df));
    // (Share slabs take the same decision as the dense layout, so that both choose the same path.)
    if (last_texel > std::int64_t(s.ns) * s.nt * s.node_texels) return false;

    const auto idx0 = hn::Sub(uv.j0, hn::Set(di, win.j_lo));
    if (narrow_windows(df) && win.narrow)
        add_window_quads<narrow_windows(df)>(df, s, sa, rows_t, uv, rows, cols, win.offset, idx0, acc);
    else
        add_window_quads<false>(df, s, sa, rows_t, uv, rows, cols, win.offset, idx0, acc);
    return true;
}

#if HWY_TARGET != HWY_SCALAR
/// The tile path for a separable basis, for the lanes of a patch (WindowUse::tile_rows), every lane active: every node
/// that some lane weights, each read from one tile of `TileRows` UV rows. False (nothing added) where the footprint
/// or the nodes spread too far.
template <int TileRows, Basis B, class DF, class Rows>
HWY_INLINE bool add_nodes_tiled(DF df, const SlabRaySetup& s, const StAxis<B, DF>& sa, const Rows& rows_t,
                                const UvTaps<DF>& uv, hn::Mask<DF> active, RgbaQ15<DF>& acc) {
    const hn::RebindToSigned<DF> di;
    constexpr std::size_t n = hn::MaxLanes(DF());
    constexpr std::size_t corners[4] = {0, 3, n - 4, n - 1};
    UvTile tile;
    if (!hn::AllTrue(df, active) || !find_uv_tile<TileRows>(df, uv, s.nu, s.nv, corners, tile)) return false;
    // A node index is monotonic in sigma (tau), which is affine in the pixel on a flat film: the corners bound it;
    // every lane is checked all the same.
    const StAxis<B, DF>& ta = rows_t.axis();
    const LaneRange cols{corner_lanes_range(di, sa.lowest(), corners).lo,
                         corner_lanes_range(di, sa.highest(), corners).hi};
    const LaneRange rows{corner_lanes_range(di, ta.lowest(), corners).lo,
                         corner_lanes_range(di, ta.highest(), corners).hi};
    constexpr int most = StAxis<B, DF>::taps + 2;
    if (cols.hi - cols.lo >= most || rows.hi - rows.lo >= most || cols.lo < 0 || rows.lo < 0 || cols.hi >= s.ns ||
        rows.hi >= s.nt)
        return false;
    const auto all = hn::RebindMask(di, active);
    if (!all_within(di, all, sa.lowest(), cols) || !all_within(di, all, sa.highest(), cols) ||
        !all_within(di, all, ta.lowest(), rows) || !all_within(di, all, ta.highest(), rows))
        return false;
    const auto i00 = tile_index(df, uv, tile);
    for (int k = rows.lo; k <= rows.hi; ++k) {
        const auto wt = rows_t.weight(k);
        for (int i = cols.lo; i <= cols.hi; ++i) {
            if (s.owned && !s.owned[std::size_t(k) * std::size_t(s.ns) + std::size_t(i)]) continue;
            const std::uint32_t* t = s.texels + node_texel_offset(s, i, k) + std::size_t(tile.offset);
            const auto wn = q15_mul(sa.weight_of(i), wt);
            add_quad_tiled<TileRows>(df, t, s.nu, i00, q15_mul(wn, uv.w00), q15_mul(wn, uv.w10), q15_mul(wn, uv.w01),
                                     q15_mul(wn, uv.w11), acc);
        }
    }
    return true;
}
#endif

/// Adds every node of slab `s` that the active lanes weight (ST axis sa along s, rows along t, UV footprint uv).
/// Gathers unless `windows` allows windows and the lanes fit them.
template <Basis B, class DF, class Rows>
HWY_INLINE void add_nodes(DF df, const SlabRaySetup& s, const StAxis<B, DF>& sa, const Rows& rows, const UvTaps<DF>& uv,
                          hn::Mask<DF> active, WindowUse& windows, RgbaQ15<DF>& acc) {
    if constexpr (hn::MaxLanes(df) >= 4) {
        if (windows.enabled && add_nodes_windowed(df, s, sa, rows, uv, active, windows.monotone, acc)) {
            ++windows.vectors;
            return;
        }
    }
    if constexpr (hn::MaxLanes(df) >= 8) {
        if (windows.enabled && windows.tile_rows > 0 &&
            (windows.tile_rows == 4 ? add_nodes_tiled<4>(df, s, sa, rows, uv, active, acc)
                                    : add_nodes_tiled<8>(df, s, sa, rows, uv, active, acc))) {
            ++windows.vectors;
            return;
        }
    }
    const StAxis<B, DF>& ta = rows.axis();
    const hn::RebindToSigned<DF> di;
    const auto ns = hn::Set(di, s.ns);
    const auto act = hn::RebindMask(di, active);
    for (int b = 0; b < StAxis<B, DF>::taps; ++b) {
        const auto row = hn::Mul(ta.node[b], ns);
        for (int a = 0; a < StAxis<B, DF>::taps; ++a)
            add_node_gathered_if_held(df, s, uv, act, node_texel_offsets(di, s, hn::Add(row, sa.node[a])),
                                      q15_mul(sa.w[a], ta.w[b]), acc);
    }
}

/// Reconstruction of the lanes that slab `s` covers (`active`, with their indices in l; other lanes: unspecified) with
/// basis B, as fixed-point sums (texel_sums-inl.h): those of disjoint node sets add exactly (distributed rendering).
/// `rows`: the t axis as LaneRows or UniformRows (unused by the linear basis).
template <Basis B, class DF, class Rows>
HWY_INLINE RgbaQ15<DF> reconstruct_sums(DF df, const SlabRaySetup& s, const SlabLanes<DF>& l, hn::Mask<DF> active,
                                        WindowUse& windows, const Rows& rows) {
    RgbaQ15<DF> acc(df);
    const UvTaps<DF> uv = bilinear_taps(df, l.mu, l.nu, s.nu, s.nv);
    if constexpr (B == Basis::linear) {
        // Each cell split along its diagonal from (i, k) to (i+1, k+1); barycentric weights. Not separable: gathers.
        using DI = hn::RebindToSigned<DF>;
        const DI di;
        const auto ns = hn::Set(di, s.ns);
        auto node = [&](hn::Vec<DI> i, hn::Vec<DI> k) { return node_texel_offsets(di, s, hn::Add(hn::Mul(k, ns), i)); };
        const auto one = hn::Set(df, 1.0f);
        hn::Vec<DF> ic, kc, fs, ft;
        cell_of(df, l.sigma, s.ns, ic, fs);
        cell_of(df, l.tau, s.nt, kc, ft);
        const auto i = hn::ConvertTo(di, ic), k = hn::ConvertTo(di, kc);
        const auto i1 = hn::Add(i, hn::Set(di, 1)), k1 = hn::Add(k, hn::Set(di, 1));
        const auto below = hn::Ge(fs, ft);
        const auto mid = hn::IfThenElse(hn::RebindMask(di, below), node(i1, k), node(i, k1));
        const auto act = hn::RebindMask(di, active);
        add_node_gathered_if_held(df, s, uv, act, node(i, k), q15(df, hn::Sub(one, hn::IfThenElse(below, fs, ft))),
                                  acc);
        add_node_gathered_if_held(df, s, uv, act, mid, q15(df, hn::Abs(hn::Sub(fs, ft))), acc);
        add_node_gathered_if_held(df, s, uv, act, node(i1, k1), q15(df, hn::Min(fs, ft)), acc);
    } else {
        add_nodes(df, s, StAxis<B, DF>(df, l.sigma, s.ns), rows, uv, active, windows, acc);
    }
    return acc;
}

/// The sums with the t axis from each lane's tau (rt).
template <Basis B, class DF>
HWY_INLINE RgbaQ15<DF> reconstruct_sums(DF df, const SlabRaySetup& s, const SlabLanes<DF>& l, hn::Mask<DF> active,
                                        WindowUse& windows) {
    const StAxis<B, DF> along_t(df, l.tau, s.nt);
    return reconstruct_sums<B>(df, s, l, active, windows, LaneRows<B, DF>{along_t});
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

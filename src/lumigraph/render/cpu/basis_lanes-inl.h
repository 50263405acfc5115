// SPDX-License-Identifier: MIT
// The ST bases over SIMD lanes, as lumigraph::st_weights (basis.h) defines them: cells, cubic B-spline weights and the
// separable bases one axis at a time. Highway per-target header: include it after <hwy/highway.h> in a kernel.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_BASIS_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_BASIS_LANES_INL_H_
#undef LUMIGRAPH_RENDER_CPU_BASIS_LANES_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_BASIS_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include "lumigraph/lightfield/basis.h"
#include "lumigraph/render/cpu/texel_sums-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Uniform cubic B-spline weights of nodes floor-1 .. floor+2 at fraction f (lumigraph::cubic_bspline_weights).
template <class DF> HWY_INLINE void cubic_weights(DF df, hn::Vec<DF> f, hn::Vec<DF> w[4]) {
    const auto sixth = hn::Set(df, 1.0f / 6.0f);
    const auto one = hn::Set(df, 1.0f), three = hn::Set(df, 3.0f);
    const auto f2 = hn::Mul(f, f), f3 = hn::Mul(f2, f), g = hn::Sub(one, f);
    w[0] = hn::Mul(hn::Mul(hn::Mul(g, g), g), sixth);
    // (3f^3 - 6f^2 + 4) / 6 and (-3f^3 + 3f^2 + 3f + 1) / 6
    w[1] = hn::Mul(hn::MulAdd(three, f3, hn::MulAdd(hn::Set(df, -6.0f), f2, hn::Set(df, 4.0f))), sixth);
    w[2] = hn::Mul(hn::MulAdd(hn::Set(df, -3.0f), f3, hn::MulAdd(three, f2, hn::MulAdd(three, f, one))), sixth);
    w[3] = hn::Mul(f3, sixth);
}

/// Cell index (clamped so that cell + 1 is a node) and fraction, as lumigraph::st_weights does.
template <class DF> HWY_INLINE void cell_of(DF df, hn::Vec<DF> x, int n, hn::Vec<DF>& cell, hn::Vec<DF>& frac) {
    cell = hn::Min(hn::Floor(x), hn::Set(df, float(n - 2)));
    frac = hn::Min(hn::Sub(x, cell), hn::Set(df, 1.0f));
}

/// One axis of a separable ST basis over the lanes: each lane's lowest and highest weighted node and the Q15 weight of
/// any node along the axis (zero outside the lane's support). Nodes are clamped to the grid, as basis.h clamps.
template <Basis B, class DF> struct StAxis {
    using DI = hn::RebindToSigned<DF>;
    using VI = hn::Vec<DI>;
    using VU = hn::Vec<hn::RebindToUnsigned<DF>>;
    static constexpr int taps = B == Basis::constant ? 1 : B == Basis::cubic ? 4 : 2;
    VI node[taps]; ///< per tap, the node index along the axis
    VU w[taps];    ///< per tap, its Q15 weight

    StAxis(DF df, hn::Vec<DF> x, int n) {
        const DI di;
        if constexpr (B == Basis::constant) {
            const auto half = hn::Set(df, 0.5f);
            node[0] = hn::ConvertTo(di, hn::Min(hn::Floor(hn::Add(x, half)), hn::Set(df, float(n - 1))));
            w[0] = q15(df, hn::Set(df, 1.0f));
        } else {
            hn::Vec<DF> c, f;
            cell_of(df, x, n, c, f);
            const auto i = hn::ConvertTo(di, c);
            if constexpr (B == Basis::cubic) {
                hn::Vec<DF> wf[4];
                cubic_weights(df, f, wf);
                for (int a = 0; a < 4; ++a) {
                    node[a] = hn::Min(hn::Max(hn::Add(i, hn::Set(di, a - 1)), hn::Zero(di)), hn::Set(di, n - 1));
                    w[a] = q15(df, wf[a]);
                }
            } else {
                node[0] = i;
                node[1] = hn::Add(i, hn::Set(di, 1));
                w[1] = q15(df, f);
                w[0] = q15_complement(w[1]);
            }
        }
    }

    /// Weight of node `k` in every lane: the sum over the taps that land on it (border taps fold onto one node).
    HWY_INLINE VU weight_of(int k) const {
        const DI di;
        const hn::RebindToUnsigned<DF> du;
        const auto kv = hn::Set(di, k);
        VU sum = hn::IfThenElseZero(hn::RebindMask(du, hn::Eq(node[0], kv)), w[0]);
        for (int a = 1; a < taps; ++a)
            sum = hn::Add(sum, hn::IfThenElseZero(hn::RebindMask(du, hn::Eq(node[a], kv)), w[a]));
        return sum;
    }
    /// Lowest and highest node index (taps are ordered along the axis).
    HWY_INLINE VI lowest() const { return node[0]; }
    HWY_INLINE VI highest() const { return node[taps - 1]; }
};

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

// SPDX-License-Identifier: MIT
// The image-order reconstruction kernel: one loop body over SIMD lanes of a scanline, compiled for every Highway
// target and dispatched once at run time; the one-lane instance of the same body handles the row's tail.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lumigraph/render/cpu/rt_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/slab_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Cell index (clamped so that cell + 1 is a node) and fraction, as lumigraph::st_weights does.
template <class DF> HWY_INLINE void cell_of(DF df, hn::Vec<DF> x, int n, hn::Vec<DF>& cell, hn::Vec<DF>& frac) {
    cell = hn::Min(hn::Floor(x), hn::Set(df, float(n - 2)));
    frac = hn::Min(hn::Sub(x, cell), hn::Set(df, 1.0f));
}

/// Accumulates RGBA of the four UV texels around (mu, nu) of every node handed to add_node().
template <class DF> struct Accumulator {
    using DI = hn::RebindToSigned<DF>;
    using DU = hn::RebindToUnsigned<DF>;
    using VF = hn::Vec<DF>;
    using VI = hn::Vec<DI>;

    DF df;
    const std::uint32_t* texels;
    VI uv_index;        ///< texel (j0, l0) within a node image
    VI step_u, step_v;  ///< to texel (j0+1, l0) and (j0, l0+1): 0 where the image has one sample along that axis
    VF w00, w10, w01, w11;
    VF r, g, b, a;

    HWY_INLINE void add_texel(VI index, VF w) {
        const DU du;
        const auto t = hn::GatherIndex(du, texels, index);
        const auto mask = hn::Set(du, 0xFFu);
        r = hn::MulAdd(w, hn::ConvertTo(df, hn::BitCast(DI(), hn::And(t, mask))), r);
        g = hn::MulAdd(w, hn::ConvertTo(df, hn::BitCast(DI(), hn::And(hn::ShiftRight<8>(t), mask))), g);
        b = hn::MulAdd(w, hn::ConvertTo(df, hn::BitCast(DI(), hn::And(hn::ShiftRight<16>(t), mask))), b);
        a = hn::MulAdd(w, hn::ConvertTo(df, hn::BitCast(DI(), hn::ShiftRight<24>(t))), a);
    }

    /// Node whose image starts at texel `node_offset`, with ST weight w.
    HWY_INLINE void add_node(VI node_offset, VF w) {
        const VI i00 = hn::Add(node_offset, uv_index);
        add_texel(i00, hn::Mul(w, w00));
        add_texel(hn::Add(i00, step_u), hn::Mul(w, w10));
        add_texel(hn::Add(i00, step_v), hn::Mul(w, w01));
        add_texel(hn::Add(hn::Add(i00, step_u), step_v), hn::Mul(w, w11));
    }

    /// RGBA8 words, rounded to nearest.
    HWY_INLINE hn::Vec<DU> pack() const {
        const DI di;
        const auto half = hn::Set(df, 0.5f), top = hn::Set(df, 255.0f);
        auto to8 = [&](VF v) { return hn::BitCast(DU(), hn::ConvertTo(di, hn::Min(hn::Add(v, half), top))); };
        return hn::Or(hn::Or(to8(r), hn::ShiftLeft<8>(to8(g))), hn::Or(hn::ShiftLeft<16>(to8(b)), hn::ShiftLeft<24>(to8(a))));
    }
};

/// RGBA8 words of the lanes that slab `s` covers (other lanes: unspecified), for basis B.
template <Basis B, class DF> HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> shade(DF df, const RtSlabSetup& s, const SlabLanes<DF>& l) {
    using DI = hn::RebindToSigned<DF>;
    const DI di;
    Accumulator<DF> acc{df, s.texels, {}, {}, {}, {}, {}, {}, {}, hn::Zero(df), hn::Zero(df), hn::Zero(df), hn::Zero(df)};

    // UV: bilinear, clamped to the edge.
    const auto mu = hn::Min(hn::Max(l.mu, hn::Zero(df)), hn::Set(df, float(s.nu - 1)));
    const auto nv = hn::Min(hn::Max(l.nu, hn::Zero(df)), hn::Set(df, float(s.nv - 1)));
    const auto j0 = hn::Min(hn::Floor(mu), hn::Set(df, float(s.nu > 1 ? s.nu - 2 : 0)));
    const auto l0 = hn::Min(hn::Floor(nv), hn::Set(df, float(s.nv > 1 ? s.nv - 2 : 0)));
    const auto fu = hn::Sub(mu, j0), fv = hn::Sub(nv, l0);
    const auto one = hn::Set(df, 1.0f);
    const auto gu = hn::Sub(one, fu), gv = hn::Sub(one, fv);
    acc.w00 = hn::Mul(gu, gv);
    acc.w10 = hn::Mul(fu, gv);
    acc.w01 = hn::Mul(gu, fv);
    acc.w11 = hn::Mul(fu, fv);
    acc.uv_index = hn::Add(hn::Mul(hn::ConvertTo(di, l0), hn::Set(di, s.nu)), hn::ConvertTo(di, j0));
    acc.step_u = hn::Set(di, s.nu > 1 ? 1 : 0);
    acc.step_v = hn::Set(di, s.nv > 1 ? s.nu : 0);

    const auto node_texels = hn::Set(di, s.node_texels);
    const auto ns = hn::Set(di, s.ns);
    auto node = [&](hn::Vec<DI> i, hn::Vec<DI> k) { return hn::Mul(hn::Add(hn::Mul(k, ns), i), node_texels); };

    if constexpr (B == Basis::constant) {
        const auto half = hn::Set(df, 0.5f);
        const auto i = hn::ConvertTo(di, hn::Min(hn::Floor(hn::Add(l.sigma, half)), hn::Set(df, float(s.ns - 1))));
        const auto k = hn::ConvertTo(di, hn::Min(hn::Floor(hn::Add(l.tau, half)), hn::Set(df, float(s.nt - 1))));
        acc.add_node(node(i, k), one);
    } else {
        hn::Vec<DF> ic, kc, fs, ft;
        cell_of(df, l.sigma, s.ns, ic, fs);
        cell_of(df, l.tau, s.nt, kc, ft);
        const auto i = hn::ConvertTo(di, ic), k = hn::ConvertTo(di, kc);
        const auto i1 = hn::Add(i, hn::Set(di, 1)), k1 = hn::Add(k, hn::Set(di, 1));
        if constexpr (B == Basis::linear) {
            // Each cell split along its diagonal from (i, k) to (i+1, k+1); barycentric weights.
            const auto below = hn::Ge(fs, ft);
            const auto mid = hn::IfThenElse(hn::RebindMask(di, below), node(i1, k), node(i, k1));
            acc.add_node(node(i, k), hn::Sub(one, hn::IfThenElse(below, fs, ft)));
            acc.add_node(mid, hn::Abs(hn::Sub(fs, ft)));
            acc.add_node(node(i1, k1), hn::Min(fs, ft));
        } else if constexpr (B == Basis::bilinear) {
            const auto gs = hn::Sub(one, fs), gt = hn::Sub(one, ft);
            acc.add_node(node(i, k), hn::Mul(gs, gt));
            acc.add_node(node(i1, k), hn::Mul(fs, gt));
            acc.add_node(node(i, k1), hn::Mul(gs, ft));
            acc.add_node(node(i1, k1), hn::Mul(fs, ft));
        } else {
            // Uniform cubic B-spline over nodes i-1 .. i+2, indices clamped to the grid.
            hn::Vec<DF> ws[4], wt[4];
            cubic_weights(df, fs, ws);
            cubic_weights(df, ft, wt);
            hn::Vec<DI> col[4], row[4];
            const auto zero = hn::Zero(di);
            for (int a = 0; a < 4; ++a) {
                col[a] = hn::Min(hn::Max(hn::Add(i, hn::Set(di, a - 1)), zero), hn::Set(di, s.ns - 1));
                row[a] = hn::Min(hn::Max(hn::Add(k, hn::Set(di, a - 1)), zero), hn::Set(di, s.nt - 1));
            }
            for (int bb = 0; bb < 4; ++bb)
                for (int a = 0; a < 4; ++a) acc.add_node(node(col[a], row[bb]), hn::Mul(ws[a], wt[bb]));
        }
    }
    return acc.pack();
}

/// Pixels x .. x + Lanes(df) - 1 of row y.
template <Basis B, class DF> HWY_INLINE void render_lanes(DF df, const RtFrame& f, int x, int y, std::uint32_t* out) {
    using DU = hn::RebindToUnsigned<DF>;
    const DU du;
    const auto xf = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
    const float yf = float(y);
    auto result = hn::Set(du, f.background);
    if (f.slabs.size() == 1) {
        const RtSlabSetup& s = f.slabs[0];
        if (s.eye_beyond_st) {
            const auto l = intersect(df, s, film_ray(df, s, xf, yf, 0), film_ray(df, s, xf, yf, 1), film_ray(df, s, xf, yf, 2));
            if (!hn::AllFalse(df, l.covered))
                result = hn::IfThenElse(hn::RebindMask(du, l.covered), shade<B>(df, s, l), result);
        }
        hn::StoreU(result, du, out);
        return;
    }
    // Several slabs: the slab rule picks each lane's slab; then each chosen slab shades its own lanes.
    SlabLanes<DF> lanes[max_slabs];
    hn::Mask<DF> chosen[max_slabs];
    choose_slabs(df, f.slabs, xf, yf, [](std::size_t) { return true; }, lanes, chosen);
    for (std::size_t i = 0; i < f.slabs.size(); ++i) {
        if (hn::AllFalse(df, chosen[i])) continue;
        result = hn::IfThenElse(hn::RebindMask(du, chosen[i]), shade<B>(df, f.slabs[i], lanes[i]), result);
    }
    hn::StoreU(result, du, out);
}

template <Basis B> void render_block_for(const RtFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    const hn::ScalableTag<float> df;
    const hn::CappedTag<float, 1> d1;
    const int n = int(hn::Lanes(df));
    for (int y = y0; y < y1; ++y) {
        std::uint32_t* row = out + std::size_t(y) * f.width;
        int x = x0;
        for (; x + n <= x1; x += n) render_lanes<B>(df, f, x, y, row + x);
        for (; x < x1; ++x) render_lanes<B>(d1, f, x, y, row + x);
    }
}

void RenderBlock(const RtFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    switch (f.basis) {
    case Basis::constant: return render_block_for<Basis::constant>(f, x0, x1, y0, y1, out);
    case Basis::linear: return render_block_for<Basis::linear>(f, x0, x1, y0, y1, out);
    case Basis::bilinear: return render_block_for<Basis::bilinear>(f, x0, x1, y0, y1, out);
    case Basis::cubic: return render_block_for<Basis::cubic>(f, x0, x1, y0, y1, out);
    }
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lumigraph::detail {

HWY_EXPORT(RenderBlock);
HWY_EXPORT(TargetName);

void rt_render_block(const RtFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    HWY_DYNAMIC_DISPATCH(RenderBlock)(frame, x0, x1, y0, y1, out);
}

const char* rt_simd_target() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

} // namespace lumigraph::detail
#endif

// SPDX-License-Identifier: MIT
// The shear-warp kernels: reconstruction of the sheared intermediate on the ST plane (affine indices, no division)
// and the bilinear warp onto the film plane, compiled for every Highway target and dispatched once at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lumigraph/render/cpu/sw_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/cpu/slab_lanes-inl.h"

#include <algorithm>
#include <cmath>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
// Helpers live in their own namespace: rt_kernel.cpp defines look-alikes in the same per-target namespace.
namespace sw {

/// Weighted sum of gathered RGBA8 words, per lane, in float.
template <class DF> struct RgbaSum {
    using DI = hn::RebindToSigned<DF>;
    using DU = hn::RebindToUnsigned<DF>;
    using VF = hn::Vec<DF>;

    DF df;
    VF r, g, b, a;

    explicit RgbaSum(DF d) : df(d), r(hn::Zero(d)), g(hn::Zero(d)), b(hn::Zero(d)), a(hn::Zero(d)) {}

    HWY_INLINE void add(const std::uint32_t* base, hn::Vec<DI> index, VF w) {
        const DU du;
        const DI di;
        const auto t = hn::GatherIndex(du, base, index);
        const auto mask = hn::Set(du, 0xFFu);
        r = hn::MulAdd(w, hn::ConvertTo(df, hn::BitCast(di, hn::And(t, mask))), r);
        g = hn::MulAdd(w, hn::ConvertTo(df, hn::BitCast(di, hn::And(hn::ShiftRight<8>(t), mask))), g);
        b = hn::MulAdd(w, hn::ConvertTo(df, hn::BitCast(di, hn::And(hn::ShiftRight<16>(t), mask))), b);
        a = hn::MulAdd(w, hn::ConvertTo(df, hn::BitCast(di, hn::ShiftRight<24>(t))), a);
    }

    /// RGBA8 words, rounded to nearest (as rt rounds).
    HWY_INLINE hn::Vec<DU> pack() const {
        const DI di;
        const auto half = hn::Set(df, 0.5f), top = hn::Set(df, 255.0f);
        auto to8 = [&](VF v) { return hn::BitCast(DU(), hn::ConvertTo(di, hn::Min(hn::Add(v, half), top))); };
        return hn::Or(hn::Or(to8(r), hn::ShiftLeft<8>(to8(g))), hn::Or(hn::ShiftLeft<16>(to8(b)), hn::ShiftLeft<24>(to8(a))));
    }
};

// ---- Reconstruction on the ST plane --------------------------------------------------------------------------------

/// What is constant along one intermediate row: tau and nu, hence the node rows, their weights and the UV row.
struct RowSetup {
    std::int32_t row_offset[4] = {}; ///< texel offset of node (0, k) for each weighted node row k
    float row_weight[4] = {};
    float ft = 0;                    ///< tau's fraction in its cell (linear basis)
    std::int32_t uv_row = 0;         ///< l0 * nu: the lower UV row of the bilinear UV footprint
    float fv = 0;
};

template <Basis B> RowSetup row_setup(const RtSlabSetup& s, const SwSlabSetup& w, int j) {
    RowSetup r;
    const float tau = std::min(std::max(w.tau_a + w.tau_b * float(j), 0.0f), float(s.nt - 1));
    const float nv = std::min(std::max(w.nu_a + w.nu_b * float(j), 0.0f), float(s.nv - 1));
    const float l0 = std::min(std::floor(nv), float(s.nv > 1 ? s.nv - 2 : 0));
    r.uv_row = std::int32_t(l0) * s.nu;
    r.fv = nv - l0;
    auto offset = [&](int k) { return std::int32_t(k) * s.ns * s.node_texels; };
    if constexpr (B == Basis::constant) {
        r.row_offset[0] = offset(int(std::min(std::floor(tau + 0.5f), float(s.nt - 1))));
        r.row_weight[0] = 1;
    } else {
        const float kc = std::min(std::floor(tau), float(s.nt - 2));
        const float ft = std::min(tau - kc, 1.0f);
        const int k = int(kc);
        r.ft = ft;
        if constexpr (B == Basis::cubic) {
            const float g = 1.0f - ft, f2 = ft * ft, f3 = f2 * ft;
            // The same polynomials, in the same order, as the vector cubic_weights (slab_lanes-inl.h).
            r.row_weight[0] = g * g * g * (1.0f / 6.0f);
            r.row_weight[1] = (3.0f * f3 + (-6.0f * f2 + 4.0f)) * (1.0f / 6.0f);
            r.row_weight[2] = (-3.0f * f3 + (3.0f * f2 + (3.0f * ft + 1.0f))) * (1.0f / 6.0f);
            r.row_weight[3] = f3 * (1.0f / 6.0f);
            for (int a = 0; a < 4; ++a) r.row_offset[a] = offset(std::clamp(k + a - 1, 0, s.nt - 1));
        } else {
            r.row_offset[0] = offset(k);
            r.row_offset[1] = offset(k + 1);
            r.row_weight[0] = 1.0f - ft;
            r.row_weight[1] = ft;
        }
    }
    return r;
}


/// Intermediate texels i .. i + Lanes(df) - 1 of the row described by `row`, for basis B.
template <Basis B, class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> reconstruct_lanes(DF df, const RtSlabSetup& s, const SwSlabSetup& w,
                                                                const RowSetup& row, int i) {
    using DI = hn::RebindToSigned<DF>;
    const DI di;
    const auto one = hn::Set(df, 1.0f), zero = hn::Zero(df);
    const auto fi = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(i)));
    // Affine in the column: no division, and indices clamp to the grid (the margin lies partly outside it).
    const auto sigma = hn::Min(hn::Max(hn::MulAdd(fi, hn::Set(df, w.sigma_b), hn::Set(df, w.sigma_a)), zero),
                               hn::Set(df, float(s.ns - 1)));
    const auto mu = hn::Min(hn::Max(hn::MulAdd(fi, hn::Set(df, w.mu_b), hn::Set(df, w.mu_a)), zero),
                            hn::Set(df, float(s.nu - 1)));
    const auto j0 = hn::Min(hn::Floor(mu), hn::Set(df, float(s.nu > 1 ? s.nu - 2 : 0)));
    const auto fu = hn::Sub(mu, j0), gu = hn::Sub(one, fu);
    const auto fv = hn::Set(df, row.fv), gv = hn::Set(df, 1.0f - row.fv);
    const auto w00 = hn::Mul(gu, gv), w10 = hn::Mul(fu, gv), w01 = hn::Mul(gu, fv), w11 = hn::Mul(fu, fv);
    const auto uv_index = hn::Add(hn::ConvertTo(di, j0), hn::Set(di, row.uv_row));
    const auto step_u = hn::Set(di, s.nu > 1 ? 1 : 0), step_v = hn::Set(di, s.nv > 1 ? s.nu : 0);
    const auto node_texels = hn::Set(di, s.node_texels);

    RgbaSum<DF> acc(df);
    // Node at column (vector) `col` and weighted row `r`, ST weight `wst`: its four UV texels.
    auto add_node = [&](hn::Vec<DI> col, int r, hn::Vec<DF> wst) {
        const auto i00 = hn::Add(hn::Add(hn::Mul(col, node_texels), hn::Set(di, row.row_offset[r])), uv_index);
        acc.add(s.texels, i00, hn::Mul(wst, w00));
        acc.add(s.texels, hn::Add(i00, step_u), hn::Mul(wst, w10));
        acc.add(s.texels, hn::Add(i00, step_v), hn::Mul(wst, w01));
        acc.add(s.texels, hn::Add(hn::Add(i00, step_u), step_v), hn::Mul(wst, w11));
    };
    if constexpr (B == Basis::constant) {
        const auto c = hn::ConvertTo(di, hn::Min(hn::Floor(hn::Add(sigma, hn::Set(df, 0.5f))), hn::Set(df, float(s.ns - 1))));
        add_node(c, 0, one);
    } else {
        const auto ic = hn::Min(hn::Floor(sigma), hn::Set(df, float(s.ns - 2)));
        const auto fs = hn::Min(hn::Sub(sigma, ic), one);
        const auto c0 = hn::ConvertTo(di, ic);
        const auto c1 = hn::Add(c0, hn::Set(di, 1));
        if constexpr (B == Basis::linear) {
            // Cells split along the diagonal from (i, k) to (i+1, k+1): barycentric weights, as rt.
            const auto ft = hn::Set(df, row.ft);
            const auto below = hn::Ge(fs, ft);
            const auto mid_col = hn::IfThenElse(hn::RebindMask(di, below), c1, c0);
            const auto mid_row = hn::IfThenElse(hn::RebindMask(di, below), hn::Set(di, row.row_offset[0]),
                                                hn::Set(di, row.row_offset[1]));
            auto add_at = [&](hn::Vec<DI> col, hn::Vec<DI> row_offset, hn::Vec<DF> wst) {
                const auto i00 = hn::Add(hn::Add(hn::Mul(col, node_texels), row_offset), uv_index);
                acc.add(s.texels, i00, hn::Mul(wst, w00));
                acc.add(s.texels, hn::Add(i00, step_u), hn::Mul(wst, w10));
                acc.add(s.texels, hn::Add(i00, step_v), hn::Mul(wst, w01));
                acc.add(s.texels, hn::Add(hn::Add(i00, step_u), step_v), hn::Mul(wst, w11));
            };
            add_node(c0, 0, hn::Sub(one, hn::IfThenElse(below, fs, ft)));
            add_at(mid_col, mid_row, hn::Abs(hn::Sub(fs, ft)));
            add_node(c1, 1, hn::Min(fs, ft));
        } else if constexpr (B == Basis::bilinear) {
            const auto gs = hn::Sub(one, fs);
            const auto t0 = hn::Set(df, row.row_weight[0]), t1 = hn::Set(df, row.row_weight[1]);
            add_node(c0, 0, hn::Mul(gs, t0));
            add_node(c1, 0, hn::Mul(fs, t0));
            add_node(c0, 1, hn::Mul(gs, t1));
            add_node(c1, 1, hn::Mul(fs, t1));
        } else {
            hn::Vec<DF> ws[4];
            cubic_weights(df, fs, ws);
            hn::Vec<DI> col[4];
            for (int a = 0; a < 4; ++a)
                col[a] = hn::Min(hn::Max(hn::Add(c0, hn::Set(di, a - 1)), hn::Zero(di)), hn::Set(di, s.ns - 1));
            for (int bb = 0; bb < 4; ++bb) {
                const auto wt = hn::Set(df, row.row_weight[bb]);
                for (int a = 0; a < 4; ++a) add_node(col[a], bb, hn::Mul(ws[a], wt));
            }
        }
    }
    return acc.pack();
}

template <Basis B> void reconstruct_block_for(const SwFrame& f, int slab, int x0, int x1, int y0, int y1) {
    const hn::ScalableTag<float> df;
    const hn::CappedTag<float, 1> d1;
    const hn::RebindToUnsigned<decltype(df)> du;
    const hn::RebindToUnsigned<decltype(d1)> du1;
    const RtSlabSetup& s = f.rt.slabs[std::size_t(slab)];
    const SwSlabSetup& w = f.slabs[std::size_t(slab)];
    const int n = int(hn::Lanes(df));
    for (int y = y0; y < y1; ++y) {
        const RowSetup row = row_setup<B>(s, w, y);
        std::uint32_t* out = w.pixels + std::size_t(y) * std::size_t(w.width);
        int x = x0;
        for (; x + n <= x1; x += n) hn::StoreU(reconstruct_lanes<B>(df, s, w, row, x), du, out + x);
        for (; x < x1; ++x) hn::StoreU(reconstruct_lanes<B>(d1, s, w, row, x), du1, out + x);
    }
}

} // namespace sw

void SwReconstructBlock(const SwFrame& f, int slab, int x0, int x1, int y0, int y1) {
    switch (f.rt.basis) {
    case Basis::constant: return sw::reconstruct_block_for<Basis::constant>(f, slab, x0, x1, y0, y1);
    case Basis::linear: return sw::reconstruct_block_for<Basis::linear>(f, slab, x0, x1, y0, y1);
    case Basis::bilinear: return sw::reconstruct_block_for<Basis::bilinear>(f, slab, x0, x1, y0, y1);
    case Basis::cubic: return sw::reconstruct_block_for<Basis::cubic>(f, slab, x0, x1, y0, y1);
    }
}

namespace sw {

// ---- The warp --------------------------------------------------------------------------------------------------------

/// Bilinear sample of slab `w`'s intermediate at the lanes' rays (clamped to its texels).
template <class DF> HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> sample(DF df, const SwSlabSetup& w, const SlabLanes<DF>& h) {
    using DI = hn::RebindToSigned<DF>;
    const DI di;
    const auto zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    const auto gx = hn::Min(hn::Max(hn::MulAdd(h.sigma, hn::Set(df, w.gx_b), hn::Set(df, w.gx_a)), zero),
                            hn::Set(df, float(w.width - 1)));
    const auto gy = hn::Min(hn::Max(hn::MulAdd(h.tau, hn::Set(df, w.gy_b), hn::Set(df, w.gy_a)), zero),
                            hn::Set(df, float(w.height - 1)));
    const auto x0 = hn::Min(hn::Floor(gx), hn::Set(df, float(w.width > 1 ? w.width - 2 : 0)));
    const auto y0 = hn::Min(hn::Floor(gy), hn::Set(df, float(w.height > 1 ? w.height - 2 : 0)));
    const auto fx = hn::Sub(gx, x0), fy = hn::Sub(gy, y0);
    const auto ex = hn::Sub(one, fx), ey = hn::Sub(one, fy);
    const auto i00 = hn::Add(hn::Mul(hn::ConvertTo(di, y0), hn::Set(di, w.width)), hn::ConvertTo(di, x0));
    const auto sx = hn::Set(di, w.width > 1 ? 1 : 0), sy = hn::Set(di, w.height > 1 ? w.width : 0);
    RgbaSum<DF> acc(df);
    acc.add(w.pixels, i00, hn::Mul(ex, ey));
    acc.add(w.pixels, hn::Add(i00, sx), hn::Mul(fx, ey));
    acc.add(w.pixels, hn::Add(i00, sy), hn::Mul(ex, fy));
    acc.add(w.pixels, hn::Add(hn::Add(i00, sx), sy), hn::Mul(fx, fy));
    return acc.pack();
}

/// Film pixels x .. x + Lanes(df) - 1 of row y.
template <class DF> HWY_INLINE void warp_lanes(DF df, const SwFrame& f, int x, int y, std::uint32_t* out) {
    using DU = hn::RebindToUnsigned<DF>;
    const DU du;
    const auto xf = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(x)));
    const float yf = float(y);
    auto result = hn::Set(du, f.rt.background);
    if (f.rt.slabs.size() == 1) {
        const RtSlabSetup& s = f.rt.slabs[0];
        if (s.eye_beyond_st && f.slabs[0].width > 0) {
            const auto h = intersect(df, s, film_ray(df, s, xf, yf, 0), film_ray(df, s, xf, yf, 1), film_ray(df, s, xf, yf, 2));
            if (!hn::AllFalse(df, h.covered))
                result = hn::IfThenElse(hn::RebindMask(du, h.covered), sample(df, f.slabs[0], h), result);
        }
        hn::StoreU(result, du, out);
        return;
    }
    // Several slabs: the slab rule of rt, the same code (slab_lanes-inl.h).
    SlabLanes<DF> hits[max_slabs];
    hn::Mask<DF> chosen[max_slabs];
    choose_slabs(df, f.rt.slabs, xf, yf, [&](std::size_t i) { return f.slabs[i].width > 0; }, hits, chosen);
    for (std::size_t i = 0; i < f.rt.slabs.size(); ++i) {
        if (hn::AllFalse(df, chosen[i])) continue;
        result = hn::IfThenElse(hn::RebindMask(du, chosen[i]), sample(df, f.slabs[i], hits[i]), result);
    }
    hn::StoreU(result, du, out);
}

} // namespace sw

void SwWarpBlock(const SwFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    const hn::ScalableTag<float> df;
    const hn::CappedTag<float, 1> d1;
    const int n = int(hn::Lanes(df));
    for (int y = y0; y < y1; ++y) {
        std::uint32_t* row = out + std::size_t(y) * std::size_t(f.rt.width);
        int x = x0;
        for (; x + n <= x1; x += n) sw::warp_lanes(df, f, x, y, row + x);
        for (; x < x1; ++x) sw::warp_lanes(d1, f, x, y, row + x);
    }
}

const char* SwTargetName() { return hwy::TargetName(HWY_TARGET); }

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lumigraph::detail {

HWY_EXPORT(SwReconstructBlock);
HWY_EXPORT(SwWarpBlock);
HWY_EXPORT(SwTargetName);

void sw_reconstruct_block(const SwFrame& frame, int slab, int x0, int x1, int y0, int y1) {
    HWY_DYNAMIC_DISPATCH(SwReconstructBlock)(frame, slab, x0, x1, y0, y1);
}

void sw_warp_block(const SwFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    HWY_DYNAMIC_DISPATCH(SwWarpBlock)(frame, x0, x1, y0, y1, out);
}

const char* sw_simd_target() { return HWY_DYNAMIC_DISPATCH(SwTargetName)(); }

} // namespace lumigraph::detail
#endif

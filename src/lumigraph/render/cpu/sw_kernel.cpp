// SPDX-License-Identifier: MIT
// The shear-warp kernels: reconstruction of the sheared intermediate on the ST plane (affine indices, no division)
// and the bilinear warp onto the film plane, compiled for every Highway target and dispatched once at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lumigraph/render/cpu/sw_kernel.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/cpu/node_sums-inl.h"
#include "lumigraph/render/cpu/slab_lanes-inl.h"
#include "lumigraph/render/cpu/texel_sums-inl.h"

#include <algorithm>
#include <cmath>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
// Helpers live in their own namespace, apart from rt_kernel.cpp's in the same per-target namespace.
namespace sw {

// ---- Reconstruction on the ST plane --------------------------------------------------------------------------------

/// Intermediate texels i .. i + Lanes(df) - 1 of row j: the indices are affine in the column (no division), tau and nu
/// constant along the row, and every lane is reconstructed with rt's code (node_sums-inl.h). Indices clamp to the grid
/// (the margin lies partly outside it).
template <Basis B, class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> intermediate_lanes(DF df, const RtSlabSetup& s,
                                                                 const SwSlabSetup& w, float tau, float nu, int i,
                                                                 WindowUse& windows) {
    const auto zero = hn::Zero(df);
    const auto fi = hn::Add(hn::Iota(df, 0.0f), hn::Set(df, float(i)));
    SlabLanes<DF> l;
    l.sigma = hn::Min(hn::Max(hn::MulAdd(fi, hn::Set(df, w.sigma_b), hn::Set(df, w.sigma_a)), zero),
                      hn::Set(df, float(s.ns - 1)));
    l.mu = hn::MulAdd(fi, hn::Set(df, w.mu_b), hn::Set(df, w.mu_a));
    l.tau = hn::Set(df, tau);
    l.nu = hn::Set(df, nu);
    l.covered = hn::FirstN(df, hn::Lanes(df));
    return reconstruct_lanes<B>(df, s, l, l.covered, windows);
}

template <Basis B> FetchCounts reconstruct_block_for(const SwFrame& f, int slab, int x0, int x1, int y0, int y1) {
    WindowUse windows{f.rt.texel_windows, true};
    const hn::ScalableTag<float> df;
    const hn::CappedTag<float, 1> d1;
    const hn::RebindToUnsigned<decltype(df)> du;
    const hn::RebindToUnsigned<decltype(d1)> du1;
    const RtSlabSetup& s = f.rt.slabs[std::size_t(slab)];
    const SwSlabSetup& w = f.slabs[std::size_t(slab)];
    const int n = int(hn::Lanes(df));
    for (int y = y0; y < y1; ++y) {
        const float tau = std::min(std::max(w.tau_a + w.tau_b * float(y), 0.0f), float(s.nt - 1));
        const float nu = w.nu_a + w.nu_b * float(y);
        std::uint32_t* out = w.pixels + std::size_t(y) * std::size_t(w.width);
        int x = x0;
        for (; x + n <= x1; x += n) hn::StoreU(intermediate_lanes<B>(df, s, w, tau, nu, x, windows), du, out + x);
        for (; x < x1; ++x) hn::StoreU(intermediate_lanes<B>(d1, s, w, tau, nu, x, windows), du1, out + x);
    }
    return {std::int64_t(y1 - y0) * ((x1 - x0) / n), windows.vectors};
}

} // namespace sw

FetchCounts SwReconstructBlock(const SwFrame& f, int slab, int x0, int x1, int y0, int y1) {
    switch (f.rt.basis) {
    case Basis::constant: return sw::reconstruct_block_for<Basis::constant>(f, slab, x0, x1, y0, y1);
    case Basis::linear: return sw::reconstruct_block_for<Basis::linear>(f, slab, x0, x1, y0, y1);
    case Basis::bilinear: return sw::reconstruct_block_for<Basis::bilinear>(f, slab, x0, x1, y0, y1);
    case Basis::cubic: return sw::reconstruct_block_for<Basis::cubic>(f, slab, x0, x1, y0, y1);
    }
    return {};
}

namespace sw {

// ---- The warp --------------------------------------------------------------------------------------------------------

/// Bilinear sample of slab `w`'s intermediate at the lanes' rays (clamped to its texels), for the active lanes: by one
/// window per intermediate row where the lanes fit one (an unrotated view always does), else by gathers.
template <class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> sample(DF df, const SwSlabSetup& w, const SlabLanes<DF>& h,
                                                     hn::Mask<DF> active, WindowUse& windows) {
    const hn::RebindToSigned<DF> di;
    // The intermediate as one node image.
    const UvTaps<DF> q = bilinear_taps(df, hn::MulAdd(h.sigma, hn::Set(df, w.gx_b), hn::Set(df, w.gx_a)),
                                       hn::MulAdd(h.tau, hn::Set(df, w.gy_b), hn::Set(df, w.gy_a)), w.width, w.height);
    RgbaQ15<DF> acc(df);
    if constexpr (hn::MaxLanes(df) >= 4) {
        const auto first = hn::FindFirstTrue(df, active);
        UvWindow win;
        if (windows.enabled && first >= 0 &&
            find_uv_window(df, q, active, std::size_t(first), std::size_t(first) + hn::CountTrue(df, active) - 1, w.width,
                           false, win) &&
            std::int64_t(win.offset) + q.step_v + 2 * std::int64_t(hn::Lanes(df)) <= std::int64_t(w.width) * w.height) {
            const auto idx0 = hn::Sub(q.j0, hn::Set(di, win.j_lo)), idx1 = hn::Add(idx0, hn::Set(di, q.step_u));
            add_quad_windowed(df, w.pixels + win.offset, q.step_v, idx0, idx1, q.w00, q.w10, q.w01, q.w11, acc);
            ++windows.vectors;
            return acc.pack();
        }
    }
    add_quad_gathered(df, w.pixels, q.index, q.step_u, q.step_v, q.w00, q.w10, q.w01, q.w11, acc);
    return acc.pack();
}

/// Film pixels x .. x + Lanes(df) - 1 of row y.
template <class DF>
HWY_INLINE void warp_lanes(DF df, const SwFrame& f, int x, int y, std::uint32_t* out, WindowUse& windows) {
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
                result = hn::IfThenElse(hn::RebindMask(du, h.covered), sample(df, f.slabs[0], h, h.covered, windows), result);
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
        result = hn::IfThenElse(hn::RebindMask(du, chosen[i]), sample(df, f.slabs[i], hits[i], chosen[i], windows), result);
    }
    hn::StoreU(result, du, out);
}

/// Widest intermediate column span that one block row of the separable warp blends; wider rows take the general warp.
constexpr int separable_max_columns = 1024;

/// Film pixels [x0, x1) of row y of a one-slab frame whose film rows run along the slab's s axis (the rays' y and z
/// constant along a row, as for any view square to the slab). tau, nu, the intermediate row pair and the row's coverage
/// are found once; the two intermediate rows are blended once per column; each pixel then blends two columns. Coverage
/// is intersect()'s, bit for bit: the same operations on the same values. False (nothing written) when the row does
/// not qualify.
template <class DF>
HWY_INLINE bool warp_row_separable(DF df, const SwFrame& f, int x0, int x1, int y, std::uint32_t* out,
                                   WindowUse& windows) {
    using DU = hn::RebindToUnsigned<DF>;
    using VU = hn::Vec<DU>;
    const DU du;
    const RtSlabSetup& s = f.rt.slabs[0];
    const SwSlabSetup& w = f.slabs[0];
    if (s.dx[1] != 0.0f || s.dx[2] != 0.0f || w.width < 2) return false;
    const float yf = float(y);

    // Row constants, by the vector code on one lane: the very values intersect() computes in every lane.
    const hn::CappedTag<float, 1> d1;
    const auto rz1 = film_ray(d1, s, hn::Zero(d1), yf, 2);
    const auto inv1 = hn::Div(hn::Set(d1, 1.0f), rz1);
    const auto p1 = hn::Mul(film_ray(d1, s, hn::Zero(d1), yf, 1), inv1);
    const auto tau1 = hn::MulAdd(hn::Set(d1, s.tau_b), p1, hn::Set(d1, s.tau_a));
    const auto nu1 = hn::MulAdd(hn::Set(d1, s.nu_b), p1, hn::Set(d1, s.nu_a));
    const float inv = hn::GetLane(inv1);
    if (hn::AllFalse(d1, covers_along_t(d1, s, rz1, tau1, nu1))) {
        for (int x = x0; x < x1; ++x) out[x] = f.rt.background;
        return true;
    }
    const auto gy = hn::Min(hn::Max(hn::MulAdd(tau1, hn::Set(d1, w.gy_b), hn::Set(d1, w.gy_a)), hn::Zero(d1)),
                            hn::Set(d1, float(w.height - 1)));
    const auto row0 = hn::Min(hn::Floor(gy), hn::Set(d1, float(w.height > 1 ? w.height - 2 : 0)));
    const auto fy = hn::Sub(gy, row0);
    const auto wy1 = hn::Set(du, hn::GetLane(q15(d1, fy))), wy0 = q15_complement(wy1);
    const std::uint32_t* lower = w.pixels + std::size_t(hn::GetLane(row0)) * std::size_t(w.width);
    const std::uint32_t* upper = lower + (w.height > 1 ? w.width : 0);

    // Intermediate column of the lanes' rays (clamped), and the block row's span of columns: monotonic in x.
    auto column = [&](auto d, hn::Vec<decltype(d)> xf, hn::Vec<decltype(d)>& sigma, hn::Vec<decltype(d)>& mu) {
        const auto q = hn::Mul(film_ray(d, s, xf, yf, 0), hn::Set(d, inv));
        sigma = hn::MulAdd(hn::Set(d, s.sigma_b), q, hn::Set(d, s.sigma_a));
        mu = hn::MulAdd(hn::Set(d, s.mu_b), q, hn::Set(d, s.mu_a));
        return hn::Min(hn::Max(hn::MulAdd(sigma, hn::Set(d, w.gx_b), hn::Set(d, w.gx_a)), hn::Zero(d)),
                       hn::Set(d, float(w.width - 1)));
    };
    auto first_column = [&](auto d, hn::Vec<decltype(d)> gx) { return hn::Min(hn::Floor(gx), hn::Set(d, float(w.width - 2))); };
    hn::Vec<decltype(d1)> unused_sigma, unused_mu;
    const float ends[2] = {hn::GetLane(first_column(d1, column(d1, hn::Set(d1, float(x0)), unused_sigma, unused_mu))),
                           hn::GetLane(first_column(d1, column(d1, hn::Set(d1, float(x1 - 1)), unused_sigma, unused_mu)))};
    const int c_lo = int(std::min(ends[0], ends[1])), columns = int(std::max(ends[0], ends[1])) + 2 - c_lo;
    if (columns > separable_max_columns) return false;

    // The two intermediate rows blended, per column: (R, B) and (G, A) sums as RgbaQ15 keeps them.
    constexpr std::size_t pad = 2 * hn::MaxLanes(df);
    HWY_ALIGN std::uint32_t rb[separable_max_columns + pad], ga[separable_max_columns + pad];
    std::fill(rb + columns, rb + columns + pad, 0u); // windows read past the last column
    std::fill(ga + columns, ga + columns + pad, 0u);
    using Sum = RgbaQ15<DF>;
    const int n = int(hn::Lanes(df));
    int c = 0;
    for (; c + n <= columns; c += n) {
        const VU t0 = hn::LoadU(du, lower + c_lo + c), t1 = hn::LoadU(du, upper + c_lo + c);
        hn::Store(hn::Add(q15_mul(Sum::rb_of(t0), wy0), q15_mul(Sum::rb_of(t1), wy1)), du, rb + c);
        hn::Store(hn::Add(q15_mul(Sum::ga_of(t0), wy0), q15_mul(Sum::ga_of(t1), wy1)), du, ga + c);
    }
    for (; c < columns; ++c) {
        const std::uint32_t m = 0x7F807F80u, a = lower[c_lo + c], b = upper[c_lo + c];
        auto blend = [&](std::uint32_t p, std::uint32_t q) {
            const hn::RebindToUnsigned<decltype(d1)> du1;
            return hn::GetLane(hn::Add(q15_mul(hn::Set(du1, p), hn::Set(du1, hn::GetLane(wy0))),
                                       q15_mul(hn::Set(du1, q), hn::Set(du1, hn::GetLane(wy1)))));
        };
        rb[c] = blend((a << 7) & m, (b << 7) & m);
        ga[c] = blend((a >> 1) & m, (b >> 1) & m);
    }

    // Each pixel: two blended columns.
    auto pixels = [&](auto d, int x) {
        using D = decltype(d);
        const hn::RebindToUnsigned<D> dun;
        const hn::RebindToSigned<D> din;
        const auto xf = hn::Add(hn::Iota(d, 0.0f), hn::Set(d, float(x)));
        hn::Vec<D> sigma, mu;
        const auto gx = column(d, xf, sigma, mu);
        const auto covered = covers_along_s(d, s, sigma, mu); // covers_along_t holds for the whole row
        const auto bg = hn::Set(dun, f.rt.background);
        if (hn::AllFalse(d, covered)) {
            hn::StoreU(bg, dun, out + x);
            return;
        }
        const auto x0f = first_column(d, gx);
        const auto fx = hn::Sub(gx, x0f);
        const auto w1 = q15(d, fx), w0 = q15_complement(w1);
        const auto i0 = hn::Sub(hn::ConvertTo(din, x0f), hn::Set(din, c_lo));
        RgbaQ15<D> acc(d);
        bool windowed = false;
        if constexpr (hn::MaxLanes(d) >= 4) {
            HWY_ALIGN std::int32_t lanes[hn::MaxLanes(d)];
            hn::Store(i0, din, lanes);
            const int nl = int(hn::Lanes(d));
            const std::int32_t lo = std::min(lanes[0], lanes[nl - 1]), hi = std::max(lanes[0], lanes[nl - 1]);
            if (hi + 1 - lo < 2 * nl) {
                const auto idx0 = hn::Sub(i0, hn::Set(din, lo)), idx1 = hn::Add(idx0, hn::Set(din, 1));
                const auto rbw = TexelWindow<decltype(dun)>::load(dun, rb + lo);
                const auto gaw = TexelWindow<decltype(dun)>::load(dun, ga + lo);
                acc.rb = hn::Add(q15_mul(rbw.pick(idx0), w0), q15_mul(rbw.pick(idx1), w1));
                acc.ga = hn::Add(q15_mul(gaw.pick(idx0), w0), q15_mul(gaw.pick(idx1), w1));
                windowed = true;
                ++windows.vectors;
            }
        }
        if (!windowed) {
            const auto i1 = hn::Add(i0, hn::Set(din, 1));
            acc.rb = hn::Add(q15_mul(hn::GatherIndex(dun, rb, i0), w0), q15_mul(hn::GatherIndex(dun, rb, i1), w1));
            acc.ga = hn::Add(q15_mul(hn::GatherIndex(dun, ga, i0), w0), q15_mul(hn::GatherIndex(dun, ga, i1), w1));
        }
        hn::StoreU(hn::IfThenElse(hn::RebindMask(dun, covered), acc.pack(), bg), dun, out + x);
    };
    int x = x0;
    for (; x + n <= x1; x += n) pixels(df, x);
    for (; x < x1; ++x) pixels(d1, x);
    return true;
}

} // namespace sw

FetchCounts SwWarpBlock(const SwFrame& f, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    WindowUse windows{f.rt.texel_windows};
    const hn::ScalableTag<float> df;
    const hn::CappedTag<float, 1> d1;
    const int n = int(hn::Lanes(df));
    // One slab seen square: the separable warp (texel_windows off: the general one everywhere, for tests).
    const bool separable = f.rt.slabs.size() == 1 && f.rt.slabs[0].eye_beyond_st && f.slabs[0].width > 0 && windows.enabled;
    for (int y = y0; y < y1; ++y) {
        std::uint32_t* row = out + std::size_t(y) * std::size_t(f.rt.width);
        if (separable && sw::warp_row_separable(df, f, x0, x1, y, row, windows)) continue;
        int x = x0;
        for (; x + n <= x1; x += n) sw::warp_lanes(df, f, x, y, row + x, windows);
        for (; x < x1; ++x) sw::warp_lanes(d1, f, x, y, row + x, windows);
    }
    return {std::int64_t(y1 - y0) * ((x1 - x0) / n), windows.vectors};
}

const char* SwTargetName() { return hwy::TargetName(HWY_TARGET); }

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lumigraph::detail {

HWY_EXPORT(SwReconstructBlock);
HWY_EXPORT(SwWarpBlock);
HWY_EXPORT(SwTargetName);

FetchCounts sw_reconstruct_block(const SwFrame& frame, int slab, int x0, int x1, int y0, int y1) {
    return HWY_DYNAMIC_DISPATCH(SwReconstructBlock)(frame, slab, x0, x1, y0, y1);
}

FetchCounts sw_warp_block(const SwFrame& frame, int x0, int x1, int y0, int y1, std::uint32_t* out) {
    return HWY_DYNAMIC_DISPATCH(SwWarpBlock)(frame, x0, x1, y0, y1, out);
}

const char* sw_simd_target() { return HWY_DYNAMIC_DISPATCH(SwTargetName)(); }

} // namespace lumigraph::detail
#endif

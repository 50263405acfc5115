// SPDX-License-Identifier: MIT
// A vector's reconstruction through the camera's lens (focal plane and aperture), shared by the rt and sw kernels:
// every node of the widened basis with its own UV lookup, gathered, summed in float and divided by the weight total.
// Highway per-target header: include it after <hwy/highway.h> in a kernel.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_LENS_SUMS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_LENS_SUMS_INL_H_
#undef LUMIGRAPH_RENDER_CPU_LENS_SUMS_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_LENS_SUMS_INL_H_
#endif

#include <hwy/highway.h>

#include "lumigraph/lightfield/aperture_kernel.h"
#include "lumigraph/render/cpu/texel_sums-inl.h"
#include "lumigraph/render/slab_ray_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// basis_profile_1d (aperture_kernel.h) over lanes.
template <Basis B, class DF> HWY_INLINE hn::Vec<DF> profile_lanes(DF df, hn::Vec<DF> x) {
    const auto zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    if constexpr (B == Basis::constant) {
        const auto half = hn::Set(df, 0.5f);
        return hn::IfThenElseZero(hn::And(hn::Ge(x, hn::Neg(half)), hn::Lt(x, half)), one);
    } else if constexpr (B == Basis::cubic) {
        const auto a = hn::Abs(x), two = hn::Set(df, 2.0f), sixth = hn::Set(df, 1.0f / 6.0f);
        const auto a2 = hn::Mul(a, a);
        // (4 - 6a^2 + 3a^3) / 6 inside, (2 - a)^3 / 6 on [1, 2)
        const auto inner = hn::Mul(
            hn::MulAdd(hn::Mul(hn::Set(df, 3.0f), a2), a, hn::MulAdd(hn::Set(df, -6.0f), a2, hn::Set(df, 4.0f))),
            sixth);
        const auto g = hn::Max(hn::Sub(two, a), zero);
        const auto outer = hn::Mul(hn::Mul(hn::Mul(g, g), g), sixth);
        return hn::IfThenElse(hn::Lt(a, one), inner, outer);
    } else {
        return hn::Max(hn::Sub(one, hn::Abs(x)), zero);
    }
}

/// The linear basis's hat (aperture_kernel.h: basis_profile) over lanes.
template <class DF> HWY_INLINE hn::Vec<DF> linear_hat_lanes(DF df, hn::Vec<DF> x, hn::Vec<DF> y) {
    const auto ax = hn::Abs(x), ay = hn::Abs(y), one = hn::Set(df, 1.0f);
    const auto same = hn::Ge(hn::Mul(x, y), hn::Zero(df));
    const auto w = hn::IfThenElse(same, hn::Sub(one, hn::Max(ax, ay)), hn::Sub(hn::Sub(one, ax), ay));
    return hn::Max(w, hn::Zero(df));
}

/// Lowest and highest value over the active lanes.
template <class DF> HWY_INLINE void active_bounds(DF df, hn::Vec<DF> v, hn::Mask<DF> active, float& lo, float& hi) {
    lo = hn::GetLane(hn::MinOfLanes(df, hn::IfThenElse(active, v, hn::Set(df, 3e38f))));
    hi = hn::GetLane(hn::MaxOfLanes(df, hn::IfThenElse(active, v, hn::Set(df, -3e38f))));
}

/// RGBA8 channel c (0..3) of texel words, as floats.
template <class DF, class VU> HWY_INLINE hn::Vec<DF> channel(DF df, VU t, int c) {
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const auto v = hn::And(hn::ShiftRightSame(t, 8 * c), hn::Set(du, 0xFFu));
    return hn::ConvertTo(df, hn::BitCast(di, v));
}

/// Reconstruction through slab `s`'s lens of the lanes `active` at continuous indices (sigma, tau) on the ST plane and
/// (mu, nu), the rays' own UV indices; other lanes must hold in-range indices (their result is unspecified). RGBA8
/// words. Float sums: the sum of the weights divides them, so a constant light field renders constant.
template <Basis B, class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> reconstruct_lens_lanes(DF df, const SlabRaySetup& s, hn::Vec<DF> sigma,
                                                                    hn::Vec<DF> tau, hn::Vec<DF> mu, hn::Vec<DF> nu,
                                                                    hn::Mask<DF> active) {
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    const float scale = s.aperture_scale, inv = 1.0f / scale;
    const float reach = float(basis_radius(B)) * scale;
    float s_lo, s_hi, t_lo, t_hi;
    active_bounds(df, sigma, active, s_lo, s_hi);
    active_bounds(df, tau, active, t_lo, t_hi);
    const int i0 = int(std::floor(s_lo - reach)), i1 = int(std::ceil(s_hi + reach));
    const int k0 = int(std::floor(t_lo - reach)), k1 = int(std::ceil(t_hi + reach));
    const auto mu0 = hn::MulAdd(hn::Set(df, s.lens_mu_b), mu, hn::Set(df, s.lens_mu_a));
    const auto nu0 = hn::MulAdd(hn::Set(df, s.lens_nu_b), nu, hn::Set(df, s.lens_nu_a));
    const auto zero = hn::Zero(df), invv = hn::Set(df, inv);
    const auto mu_max = hn::Set(df, float(s.nu - 1)), nu_max = hn::Set(df, float(s.nv - 1));
    const auto mu_cell = hn::Set(df, float(s.nu > 1 ? s.nu - 2 : 0)),
               nu_cell = hn::Set(df, float(s.nv > 1 ? s.nv - 2 : 0));
    const std::int32_t step_u = s.nu > 1 ? 1 : 0, step_v = s.nv > 1 ? s.nu : 0;
    auto r = zero, g = zero, b = zero, a = zero, total = zero;
    for (int k = k0; k <= k1; ++k) {
        const auto dt = hn::Mul(hn::Sub(tau, hn::Set(df, float(k))), invv);
        hn::Vec<DF> wt = hn::Set(df, 1.0f);
        if constexpr (B != Basis::linear) {
            wt = profile_lanes<B>(df, dt);
            if (hn::AllFalse(df, hn::And(active, hn::Gt(wt, zero)))) continue;
        }
        const int kc = std::clamp(k, 0, s.nt - 1);
        // The row of every lane's bilinear UV footprint in node row kc.
        const auto y = hn::Min(hn::Max(hn::Add(nu0, hn::Set(df, s.lens_nu_node * float(kc))), zero), nu_max);
        const auto y0 = hn::Min(hn::Floor(y), nu_cell);
        const auto fy = hn::Sub(y, y0), gy = hn::Sub(hn::Set(df, 1.0f), fy);
        const auto row = hn::Mul(hn::ConvertTo(di, y0), hn::Set(di, s.nu));
        for (int i = i0; i <= i1; ++i) {
            const auto ds = hn::Mul(hn::Sub(sigma, hn::Set(df, float(i))), invv);
            hn::Vec<DF> w;
            if constexpr (B == Basis::linear) {
                w = linear_hat_lanes(df, ds, dt);
            } else {
                w = hn::Mul(profile_lanes<B>(df, ds), wt);
            }
            if (hn::AllFalse(df, hn::And(active, hn::Gt(w, zero)))) continue;
            const int ic = std::clamp(i, 0, s.ns - 1);
            const auto x = hn::Min(hn::Max(hn::Add(mu0, hn::Set(df, s.lens_mu_node * float(ic))), zero), mu_max);
            const auto x0 = hn::Min(hn::Floor(x), mu_cell);
            const auto fx = hn::Sub(x, x0), gx = hn::Sub(hn::Set(df, 1.0f), fx);
            const std::int32_t node = (kc * s.ns + ic) * s.node_texels;
            const auto at = hn::Add(hn::Add(row, hn::ConvertTo(di, x0)), hn::Set(di, node));
            const auto at_v = hn::Add(at, hn::Set(di, step_v));
            TexelPairs<hn::RebindToUnsigned<DF>> lower, upper;
            if (step_u == 1) { // (x0 <= nu - 2: texel x0 + 1 follows in its row)
                lower = gather_pairs(du, s.texels, at);
                upper = gather_pairs(du, s.texels, at_v);
            } else { // one column: texel x0 + 1 is x0
                const auto low = hn::GatherIndex(du, s.texels, at), high = hn::GatherIndex(du, s.texels, at_v);
                lower = {low, low};
                upper = {high, high};
            }
            const auto t00 = lower.first, t10 = lower.second, t01 = upper.first, t11 = upper.second;
            const auto w00 = hn::Mul(w, hn::Mul(gx, gy)), w10 = hn::Mul(w, hn::Mul(fx, gy));
            const auto w01 = hn::Mul(w, hn::Mul(gx, fy)), w11 = hn::Mul(w, hn::Mul(fx, fy));
            auto add = [&](hn::Vec<DF>& acc, int c) {
                acc = hn::MulAdd(w00, channel(df, t00, c), acc);
                acc = hn::MulAdd(w10, channel(df, t10, c), acc);
                acc = hn::MulAdd(w01, channel(df, t01, c), acc);
                acc = hn::MulAdd(w11, channel(df, t11, c), acc);
            };
            add(r, 0);
            add(g, 1);
            add(b, 2);
            add(a, 3);
            total = hn::Add(total, w);
        }
    }
    // Divide by the weight total and round half up, as the reference rounds.
    const auto norm = hn::Div(hn::Set(df, 1.0f), hn::Max(total, hn::Set(df, 1e-30f)));
    auto to8 = [&](hn::Vec<DF> c) {
        const auto v = hn::Min(hn::Max(hn::Floor(hn::MulAdd(c, norm, hn::Set(df, 0.5f))), zero), hn::Set(df, 255.0f));
        return hn::BitCast(du, hn::ConvertTo(di, v));
    };
    return hn::Or(hn::Or(to8(r), hn::ShiftLeft<8>(to8(g))),
                  hn::Or(hn::ShiftLeft<16>(to8(b)), hn::ShiftLeft<24>(to8(a))));
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

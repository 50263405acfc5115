// SPDX-License-Identifier: MIT
// The slab rule over SIMD lanes, shared by the rt and sw kernels: one intersection and one slab choice, so both
// methods cover exactly the same pixels. Highway per-target header: include it after <hwy/highway.h> in a kernel.

// Re-included once per target by foreach_target: the guard toggles with HWY_TARGET_TOGGLE.
#if defined(LUMIGRAPH_RENDER_CPU_SLAB_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LUMIGRAPH_RENDER_CPU_SLAB_LANES_INL_H_
#undef LUMIGRAPH_RENDER_CPU_SLAB_LANES_INL_H_
#else
#define LUMIGRAPH_RENDER_CPU_SLAB_LANES_INL_H_
#endif

#include <hwy/highway.h>

#include "lumigraph/render/cpu/rt_frame.h"

#include <cmath>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// Lanes' intersection with one slab (continuous indices) and which lanes it covers (slab_rule.h).
template <class DF> struct SlabLanes {
    hn::Vec<DF> sigma, tau, mu, nu;
    hn::Vec<DF> q, p; ///< R.x / R.z and R.y / R.z (intersect() only: sw's warp reads them)
    hn::Mask<DF> covered;
};

/// film_ray's row term, r0 + y dy along `axis`: one expression for every path (rows and patches), so that the
/// compiler contracts it alike everywhere.
HWY_INLINE float film_row_term(const SlabRaySetup& s, float y, int axis) {
    return s.r0[axis] + y * s.dy[axis];
}

/// Component `axis` of the slab-space rays through pixel centres (xf, y): r0 + x dx + y dy.
template <class DF> HWY_INLINE hn::Vec<DF> film_ray(DF df, const SlabRaySetup& s, hn::Vec<DF> xf, float y, int axis) {
    return hn::MulAdd(xf, hn::Set(df, s.dx[axis]), hn::Set(df, film_row_term(s, y, axis)));
}

/// The lanes of a patch of 4 x Lanes / 4 film pixels: lane i is pixel (x + i % 4, y + i / 4). Its rays' x offsets
/// from the patch's column x, i % 4.
template <class DF> HWY_INLINE hn::Vec<DF> patch_columns(DF df) {
    const hn::RebindToSigned<DF> di;
    return hn::ConvertTo(df, hn::And(hn::Iota(di, 0), hn::Set(di, 3)));
}

/// Film rows of a patch: 4 columns by Lanes / 4 rows.
template <class DF> constexpr int patch_rows(DF) {
    return int(hn::MaxLanes(DF()) / 4);
}

/// film_ray's row term for a patch from film row y, lane by lane: the very number film_ray adds for the lane's row.
template <class DF> HWY_INLINE hn::Vec<DF> patch_row_term(DF df, const SlabRaySetup& s, int y, int axis) {
    HWY_ALIGN float t[hn::MaxLanes(df)];
    for (std::size_t i = 0; i < hn::Lanes(df); ++i) t[i] = film_row_term(s, float(y + int(i / 4)), axis);
    return hn::Load(df, t);
}

/// The rows (4 or 8) of a tile of Lanes / 2 columns that holds every patch's bilinear footprint in an image whose
/// column and row indices are column_scale q + .. and row_scale p + .. (q, p = R.x / R.z, R.y / R.z) on a film parallel
/// to the slab planes (`inv` = 1 / R.z), or 0 where no tile would. The map is affine there, so every patch's footprint
/// has the same extent; one of extent e meets at most floor(e) + 2 rows, +1 for the bilinear's upper row (columns
/// likewise).
template <class DF>
int patch_tile_rows_for(DF df, const SlabRaySetup& s, double inv, double column_scale, double row_scale) {
    const double up = patch_rows(df) - 1, columns = double(hn::Lanes(df) / 2);
    const double rows_extent = std::abs(row_scale * inv) * (3 * std::abs(s.dx[1]) + up * std::abs(s.dy[1]));
    const double columns_extent = std::abs(column_scale * inv) * (3 * std::abs(s.dx[0]) + up * std::abs(s.dy[0]));
    if (columns_extent + 2 >= columns) return 0;
    return rows_extent + 2 < 4 ? 4 : rows_extent + 2 < 8 ? 8 : 0;
}

/// The slab rule's conditions on sigma and mu (slab_rule.h): the ST point on the node grid and the UV point inside the
/// UV extent, along s.
template <class DF>
HWY_INLINE hn::Mask<DF> covers_along_s(DF df, const SlabRaySetup& s, hn::Vec<DF> sigma, hn::Vec<DF> mu) {
    const auto zero = hn::Zero(df), half = hn::Set(df, 0.5f);
    return hn::And(hn::And(hn::Ge(sigma, zero), hn::Le(sigma, hn::Set(df, float(s.ns - 1)))),
                   hn::And(hn::Ge(mu, hn::Neg(half)), hn::Le(mu, hn::Set(df, float(s.nu) - 0.5f))));
}

/// The rest of the slab rule: the ray leaving through the ST plane towards the UV plane (R.z < 0), and the same
/// conditions along t.
template <class DF>
HWY_INLINE hn::Mask<DF> covers_along_t(DF df, const SlabRaySetup& s, hn::Vec<DF> rz, hn::Vec<DF> tau, hn::Vec<DF> nu) {
    const auto zero = hn::Zero(df), half = hn::Set(df, 0.5f);
    return hn::And(hn::Lt(rz, zero),
                   hn::And(hn::And(hn::Ge(tau, zero), hn::Le(tau, hn::Set(df, float(s.nt - 1)))),
                           hn::And(hn::Ge(nu, hn::Neg(half)), hn::Le(nu, hn::Set(df, float(s.nv) - 0.5f)))));
}

/// The lanes' indices in slab `s` for rays (rx, ry, rz) and which lanes it covers; uncovered lanes are pinned to index
/// 0.
template <class DF>
HWY_INLINE SlabLanes<DF> intersect(DF df, const SlabRaySetup& s, hn::Vec<DF> rx, hn::Vec<DF> ry, hn::Vec<DF> rz) {
    SlabLanes<DF> l;
    const auto inv = hn::Div(hn::Set(df, 1.0f), rz);
    const auto q = hn::Mul(rx, inv), p = hn::Mul(ry, inv);
    l.sigma = hn::MulAdd(hn::Set(df, s.sigma_b), q, hn::Set(df, s.sigma_a));
    l.tau = hn::MulAdd(hn::Set(df, s.tau_b), p, hn::Set(df, s.tau_a));
    l.mu = hn::MulAdd(hn::Set(df, s.mu_b), q, hn::Set(df, s.mu_a));
    l.nu = hn::MulAdd(hn::Set(df, s.nu_b), p, hn::Set(df, s.nu_a));
    const auto m = hn::And(covers_along_t(df, s, rz, l.tau, l.nu), covers_along_s(df, s, l.sigma, l.mu));
    l.covered = m;
    // Uncovered lanes (possibly NaN or huge) are pinned to index 0 so every later load stays in bounds.
    l.sigma = hn::IfThenElseZero(m, l.sigma);
    l.tau = hn::IfThenElseZero(m, l.tau);
    l.mu = hn::IfThenElseZero(m, l.mu);
    l.nu = hn::IfThenElseZero(m, l.nu);
    l.q = hn::IfThenElseZero(m, q);
    l.p = hn::IfThenElseZero(m, p);
    return l;
}

/// The slab rule for several slabs: chosen[i] holds the lanes whose ray slab i covers and faces most squarely
/// (largest -R.z; rigid transforms keep |R|), ties to the lower index; lanes[i] is slab i's intersection. Slabs for
/// which usable(i) is false (eye on the object's side, nothing to sample) choose no lane.
template <class DF, class Usable>
HWY_INLINE void choose_slabs(DF df, const std::vector<SlabRaySetup>& slabs, hn::Vec<DF> xf, float y, Usable usable,
                             SlabLanes<DF>* lanes, hn::Mask<DF>* chosen) {
    auto best_score = hn::Zero(df);
    auto any = hn::FirstN(df, 0);
    for (std::size_t i = 0; i < slabs.size(); ++i) {
        const SlabRaySetup& s = slabs[i];
        chosen[i] = hn::FirstN(df, 0);
        if (!s.eye_can_see || !usable(i)) continue;
        const auto rz = film_ray(df, s, xf, y, 2);
        lanes[i] = intersect(df, s, film_ray(df, s, xf, y, 0), film_ray(df, s, xf, y, 1), rz);
        const auto score = hn::Neg(rz);
        const auto better = hn::And(lanes[i].covered, hn::Or(hn::Not(any), hn::Gt(score, best_score)));
        best_score = hn::IfThenElse(better, score, best_score);
        for (std::size_t j = 0; j < i; ++j) chosen[j] = hn::AndNot(better, chosen[j]);
        chosen[i] = better;
        any = hn::Or(any, better);
    }
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif

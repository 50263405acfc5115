// SPDX-License-Identifier: MIT
// The depth path a SIMD vector of rays at a time, in double precision: every function here is the lane-wise twin of
// one in depth_corrected_reconstruction.cpp, with the same operations in the same order (no contraction into fused
// multiply-adds: both files are built with -ffp-contract=off), so each lane gets the per-ray code's bits. Rays whose
// candidates need the vote of the nodes around wait in a queue until they fill a vector of their own.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lumigraph/render/cpu/depth_lanes.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/cpu/depth_lanes.h"

#include <algorithm>
#include <cmath>
#include <limits>

HWY_BEFORE_NAMESPACE();
namespace lumigraph::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace depth_lanes { // (per target; the other kernels' lane types have other names, but keep these apart)

using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;
constexpr std::size_t most_lanes = hn::MaxLanes(D());

/// bilinear_taps per lane: the lower and upper sample columns and rows (as doubles) and the four weights.
struct LaneTaps {
    V j0, j1, l0, l1;
    V w[4];
};

HWY_INLINE LaneTaps lane_taps(const SlabGeometry& g, V mu, V nu) {
    const D d;
    const V one = hn::Set(d, 1.0), last_u = hn::Set(d, double(g.nu - 1)), last_v = hn::Set(d, double(g.nv - 1));
    mu = hn::Min(hn::Max(mu, hn::Zero(d)), last_u);
    nu = hn::Min(hn::Max(nu, hn::Zero(d)), last_v);
    LaneTaps t;
    t.j0 = hn::Floor(mu); // (truncation of a non-negative index)
    t.l0 = hn::Floor(nu);
    t.j1 = hn::Min(hn::Add(t.j0, one), last_u);
    t.l1 = hn::Min(hn::Add(t.l0, one), last_v);
    const V fu = hn::Sub(mu, t.j0), fv = hn::Sub(nu, t.l0);
    const V gu = hn::Sub(one, fu), gv = hn::Sub(one, fv);
    t.w[0] = hn::Mul(gu, gv);
    t.w[1] = hn::Mul(fu, gv);
    t.w[2] = hn::Mul(gu, fv);
    t.w[3] = hn::Mul(fu, fv);
    return t;
}

/// The lanes' four taps in node (i, k) of each lane: texel offsets into the slab's depth maps (always dense) and, for a
/// dense slab, its samples; as exact doubles (below 2^53). Fetched by hardware gathers with 64-bit indices on AVX2 and
/// AVX3, lane by lane elsewhere and for a share slab's samples (Slab::node_image).
struct LaneTexels {
    V at[4];
    V node_i, node_k;

    LaneTexels(const SlabGeometry& g, V i, V k, const LaneTaps& t) : node_i(i), node_k(k) {
        const D d;
        const V node = hn::Mul(hn::Add(hn::Mul(k, hn::Set(d, double(g.ns))), i), hn::Set(d, double(g.node_pixels())));
        const V nu = hn::Set(d, double(g.nu));
        const V r0 = hn::Add(node, hn::Mul(t.l0, nu)), r1 = hn::Add(node, hn::Mul(t.l1, nu));
        at[0] = hn::Add(r0, t.j0);
        at[1] = hn::Add(r0, t.j1);
        at[2] = hn::Add(r1, t.j0);
        at[3] = hn::Add(r1, t.j1);
    }
    /// The depth samples of the four taps.
    void depths(const Slab& slab, V z[4]) const {
        const D d;
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2 // (AVX2, and every AVX-512 target below)
        const hn::RebindToSigned<D> di;
        const hn::Rebind<float, D> df;
        for (int t = 0; t < 4; ++t) {
            const auto index = hn::ConvertTo(di, at[t]);
#if HWY_TARGET <= HWY_AVX3
            z[t] = hn::PromoteTo(d, hn::Vec<decltype(df)>{_mm512_i64gather_ps(index.raw, slab.depth(), 4)});
#else
            z[t] = hn::PromoteTo(d, hn::Vec<decltype(df)>{_mm256_i64gather_ps(slab.depth(), index.raw, 4)});
#endif
        }
#else
        HWY_ALIGN double offset[4][most_lanes], out[4][most_lanes];
        for (int t = 0; t < 4; ++t) hn::Store(at[t], d, offset[t]);
        const float* depth = slab.depth();
        for (std::size_t n = 0; n < hn::Lanes(d); ++n)
            for (int t = 0; t < 4; ++t) out[t][n] = depth[std::size_t(offset[t][n])];
        for (int t = 0; t < 4; ++t) z[t] = hn::Load(d, out[t]);
#endif
    }
    /// The RGBA channels of the four taps: rgba[t][channel].
    void colours(const Slab& slab, V rgba[4][4]) const {
        const D d;
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
        if (!slab.node_texel_offsets()) {
            const hn::RebindToSigned<D> di;
            const hn::Rebind<std::int32_t, D> d32;
            const auto* base = reinterpret_cast<const int*>(slab.samples());
            const auto byte = hn::Set(d32, 0xFF);
            for (int t = 0; t < 4; ++t) {
                const auto index = hn::ConvertTo(di, at[t]);
#if HWY_TARGET <= HWY_AVX3
                const hn::Vec<decltype(d32)> word{_mm512_i64gather_epi32(index.raw, base, 4)};
#else
                const hn::Vec<decltype(d32)> word{_mm256_i64gather_epi32(base, index.raw, 4)};
#endif
                rgba[t][0] = hn::PromoteTo(d, hn::And(word, byte));
                rgba[t][1] = hn::PromoteTo(d, hn::And(hn::ShiftRight<8>(word), byte));
                rgba[t][2] = hn::PromoteTo(d, hn::And(hn::ShiftRight<16>(word), byte));
                rgba[t][3] = hn::PromoteTo(d, hn::And(hn::ShiftRight<24>(word), byte));
            }
            return;
        }
#endif
        HWY_ALIGN double offset[4][most_lanes], out[4][4][most_lanes], i[most_lanes], k[most_lanes];
        for (int t = 0; t < 4; ++t) hn::Store(at[t], d, offset[t]);
        hn::Store(node_i, d, i);
        hn::Store(node_k, d, k);
        const std::size_t node_pixels = slab.geometry().node_pixels();
        for (std::size_t n = 0; n < hn::Lanes(d); ++n) {
            // (The offsets count from node (0, 0) of a dense layout; node_image knows the share's.)
            const Rgba8* node = slab.node_image(int(i[n]), int(k[n]));
            const std::size_t own =
                (std::size_t(k[n]) * std::size_t(slab.geometry().ns) + std::size_t(i[n])) * node_pixels;
            for (int t = 0; t < 4; ++t) {
                const Rgba8 p = node[std::size_t(offset[t][n]) - own];
                out[t][0][n] = p.r;
                out[t][1][n] = p.g;
                out[t][2][n] = p.b;
                out[t][3][n] = p.a;
            }
        }
        for (int t = 0; t < 4; ++t)
            for (int c = 0; c < 4; ++c) rgba[t][c] = hn::Load(d, out[t][c]);
    }
};

/// depth_over_taps per lane.
HWY_INLINE V lane_depth_over_taps(const V z[4], const V w[4], V edge) {
    const D d;
    V sum = hn::Zero(d), weight = hn::Zero(d), best_w = hn::Set(d, -1.0);
    V lo = hn::Set(d, std::numeric_limits<double>::infinity()), hi = hn::Neg(lo);
    const V nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
    V nearest = nan;
    for (int n = 0; n < 4; ++n) {
        const M known = hn::Not(hn::IsNaN(z[n]));
        sum = hn::IfThenElse(known, hn::Add(sum, hn::Mul(w[n], z[n])), sum);
        weight = hn::IfThenElse(known, hn::Add(weight, w[n]), weight);
        lo = hn::IfThenElse(known, hn::Min(lo, z[n]), lo);
        hi = hn::IfThenElse(known, hn::Max(hi, z[n]), hi);
        const M better = hn::And(known, hn::Gt(w[n], best_w));
        best_w = hn::IfThenElse(better, w[n], best_w);
        nearest = hn::IfThenElse(better, z[n], nearest);
    }
    const V blended = hn::IfThenElse(hn::Gt(hn::Sub(hi, lo), edge), nearest, hn::Div(sum, weight));
    return hn::IfThenElse(hn::Le(weight, hn::Zero(d)), nan, blended);
}

/// RayInSlab per lane: the rays' crossings of the ST and UV planes.
struct LaneRay {
    V st_x, st_y, uv_x, uv_y;
};

HWY_INLINE LaneRay lane_ray(const SlabGeometry& g, V sigma, V tau, V mu, V nu) {
    const D d;
    const V half = hn::Set(d, 0.5);
    return {
        hn::Add(hn::Set(d, g.st.x0), hn::Div(hn::Mul(sigma, hn::Set(d, g.st.width())), hn::Set(d, double(g.ns - 1)))),
        hn::Add(hn::Set(d, g.st.y0), hn::Div(hn::Mul(tau, hn::Set(d, g.st.height())), hn::Set(d, double(g.nt - 1)))),
        hn::Add(hn::Set(d, g.uv.x0),
                hn::Div(hn::Mul(hn::Add(mu, half), hn::Set(d, g.uv.width())), hn::Set(d, double(g.nu)))),
        hn::Add(hn::Set(d, g.uv.y0),
                hn::Div(hn::Mul(hn::Add(nu, half), hn::Set(d, g.uv.height())), hn::Set(d, double(g.nv))))};
}

/// DepthPoint per lane.
struct LanePoint {
    V x, y, z, k;
    V mu0, mu_step, nu0, nu_step;
};

HWY_INLINE LanePoint lane_point(const SlabGeometry& g, const LaneRay& r, V z) {
    const D d;
    const V st_z = hn::Set(d, g.st_z), f = hn::Div(z, st_z), one = hn::Set(d, 1.0), half = hn::Set(d, 0.5);
    LanePoint p;
    p.x = hn::Add(r.uv_x, hn::Mul(f, hn::Sub(r.st_x, r.uv_x)));
    p.y = hn::Add(r.uv_y, hn::Mul(f, hn::Sub(r.st_y, r.uv_y)));
    p.z = z;
    p.k = hn::Div(st_z, hn::Sub(st_z, z));
    const V su = hn::Set(d, g.nu / g.uv.width()), sv = hn::Set(d, g.nv / g.uv.height());
    const V node_dx = hn::Set(d, g.st.width() / (g.ns - 1)), node_dy = hn::Set(d, g.st.height() / (g.nt - 1));
    const V rest = hn::Sub(one, p.k);
    p.mu0 = hn::Sub(
        hn::Mul(hn::Sub(hn::Add(hn::Mul(p.k, p.x), hn::Mul(rest, hn::Set(d, g.st.x0))), hn::Set(d, g.uv.x0)), su),
        half);
    p.mu_step = hn::Mul(hn::Mul(rest, node_dx), su);
    p.nu0 = hn::Sub(
        hn::Mul(hn::Sub(hn::Add(hn::Mul(p.k, p.y), hn::Mul(rest, hn::Set(d, g.st.y0))), hn::Set(d, g.uv.y0)), sv),
        half);
    p.nu_step = hn::Mul(hn::Mul(rest, node_dy), sv);
    return p;
}

/// node_lookup per lane: node (i, k)'s continuous sample indices of p.
HWY_INLINE void lane_lookup(const LanePoint& p, V i, V k, V& mu, V& nu) {
    mu = hn::Add(p.mu0, hn::Mul(i, p.mu_step));
    nu = hn::Add(p.nu0, hn::Mul(k, p.nu_step));
}

/// node_fixed_point per lane for the four nodes around each lane's ray at once (nodes[n]: i0 + n % 2, k0 + n / 2),
/// step by step, so that the four chains of dependent gathers overlap.
HWY_INLINE void lane_fixed_points(const Slab& slab, const LaneRay& r, const V i[4], const V k[4], const V start[4],
                                  V edge, V fixed[4]) {
    const D d;
    const SlabGeometry& g = slab.geometry();
    const V tolerance = hn::Set(d, depth_rule::fixed_point_tolerance * g.st_z);
    auto depth_seen = [&](int n, V z) {
        V mu, nu;
        lane_lookup(lane_point(g, r, z), i[n], k[n], mu, nu);
        const LaneTaps t = lane_taps(g, mu, nu);
        V seen[4];
        LaneTexels(g, i[n], k[n], t).depths(slab, seen);
        return lane_depth_over_taps(seen, t.w, edge);
    };
    V z[4];
    M active[4];
    for (int n = 0; n < 4; ++n) {
        z[n] = start[n];
        fixed[n] = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
        active[n] = hn::Not(hn::IsNaN(z[n]));
    }
    for (int step = 0; step < depth_rule::fixed_point_steps; ++step) {
        bool any = false;
        for (int n = 0; n < 4; ++n) {
            if (hn::AllFalse(d, active[n])) continue;
            any = true;
            const V next = depth_seen(n, hn::IfThenElseZero(active[n], z[n])); // (finished lanes: somewhere harmless)
            const M done = hn::And(active[n], hn::Le(hn::Abs(hn::Sub(next, z[n])), tolerance));
            fixed[n] = hn::IfThenElse(done, next, fixed[n]);
            active[n] = hn::AndNot(done, active[n]);
            z[n] = hn::IfThenElse(active[n], next, z[n]);
            active[n] = hn::AndNot(hn::IsNaN(z[n]), active[n]);
        }
        if (!any) break;
    }
    for (int n = 0; n < 4; ++n) {
        if (hn::AllFalse(d, active[n])) continue;
        const V seen = depth_seen(n, hn::IfThenElseZero(active[n], z[n]));
        fixed[n] = hn::IfThenElse(hn::And(active[n], hn::Le(hn::Abs(hn::Sub(seen, z[n])), edge)), z[n], fixed[n]);
    }
}

/// What depth_proxy starts from, per lane: the ray, its cell, and the eight candidates (each of the four nodes' start
/// depth and fixed point; NaN where it has none).
struct LaneCandidates {
    LaneRay ray;
    V i0, k0;
    V start[4], fixed[4];
};

/// The ray and its cell of LaneCandidates (the candidates left to fill).
HWY_INLINE LaneCandidates lane_cell(const SlabGeometry& g, V sigma, V tau, V mu, V nu) {
    const D d;
    LaneCandidates c;
    c.ray = lane_ray(g, sigma, tau, mu, nu);
    c.i0 = hn::Min(hn::Max(hn::Floor(sigma), hn::Zero(d)), hn::Set(d, double(g.ns - 2)));
    c.k0 = hn::Min(hn::Max(hn::Floor(tau), hn::Zero(d)), hn::Set(d, double(g.nt - 2)));
    return c;
}

HWY_INLINE LaneCandidates lane_candidates(const Slab& slab, V sigma, V tau, V mu, V nu, V edge) {
    const D d;
    const SlabGeometry& g = slab.geometry();
    LaneCandidates c = lane_cell(g, sigma, tau, mu, nu);
    const V one = hn::Set(d, 1.0);
    const LaneTaps at_ray = lane_taps(g, mu, nu);
    V i[4], k[4];
    for (int n = 0; n < 4; ++n) {
        i[n] = n % 2 ? hn::Add(c.i0, one) : c.i0;
        k[n] = n / 2 ? hn::Add(c.k0, one) : c.k0;
        V z[4];
        LaneTexels(g, i[n], k[n], at_ray).depths(slab, z);
        c.start[n] = lane_depth_over_taps(z, at_ray.w, edge);
    }
    lane_fixed_points(slab, c.ray, i, k, c.start, edge, c.fixed);
    return c;
}

/// surface_at per lane, for the lanes `active`, each on its own surface z (depth_rule::far_z: a miss).
HWY_INLINE void lane_surface_at(const Slab& slab, Basis basis, V sigma, V tau, const LaneRay& r, V z, M active,
                                V out[4]) {
    const D d;
    const SlabGeometry& g = slab.geometry();
    const V edge = hn::Set(d, depth_rule::same_surface * g.st_z), one = hn::Set(d, 1.0);
    const M far = hn::Lt(z, hn::Set(d, depth_rule::far_limit(g)));
    const hn::Rebind<float, D> df;
    HWY_ALIGN double node_i[max_basis_nodes][most_lanes], node_k[max_basis_nodes][most_lanes];
    HWY_ALIGN float node_w[max_basis_nodes][most_lanes];
    HWY_ALIGN double lane_sigma[most_lanes], lane_tau[most_lanes];
    hn::Store(sigma, d, lane_sigma);
    hn::Store(tau, d, lane_tau);
    int count = 0; // (st_weights's count depends on the basis alone: the same in every lane)
    for (std::size_t n = 0; n < hn::Lanes(d); ++n) {
        NodeWeight w[max_basis_nodes];
        count = st_weights(basis, float(lane_sigma[n]), float(lane_tau[n]), g.ns, g.nt, w);
        for (int j = 0; j < count; ++j) {
            node_i[j][n] = w[j].i;
            node_k[j][n] = w[j].k;
            node_w[j][n] = w[j].weight;
        }
    }
    const LanePoint at = lane_point(g, r, z);
    V sum[4] = {hn::Zero(d), hn::Zero(d), hn::Zero(d), hn::Zero(d)}, total = hn::Zero(d);
    for (int j = 0; j < count; ++j) {
        const auto wf = hn::LoadU(df, node_w[j]);
        const V w = hn::PromoteTo(d, wf);
        const M use = hn::And(active, hn::Ne(w, hn::Zero(d)));
        if (hn::AllFalse(d, use)) continue;
        const V i = hn::LoadU(d, node_i[j]), k = hn::LoadU(d, node_k[j]);
        V node_mu, node_nu;
        lane_lookup(at, i, k, node_mu, node_nu);
        const LaneTaps taps = lane_taps(g, node_mu, node_nu);
        const LaneTexels texels(g, i, k, taps);
        V depth[4], rgba[4][4];
        texels.depths(slab, depth);
        texels.colours(slab, rgba);
        // surface_colour: the samples on the surface (with `far`, the misses), else all four or (far) none.
        V tw[4], tap_total = hn::Zero(d);
        for (int t = 0; t < 4; ++t) {
            const M known = hn::Not(hn::IsNaN(depth[t]));
            const M on = hn::Or(hn::And(known, hn::Le(hn::Abs(hn::Sub(depth[t], z)), edge)), hn::AndNot(known, far));
            tw[t] = hn::IfThenElseZero(on, taps.w[t]);
            tap_total = hn::Add(tap_total, tw[t]);
        }
        const M none = hn::Not(hn::Gt(tap_total, hn::Zero(d)));
        const M all_four = hn::AndNot(far, none);
        for (int t = 0; t < 4; ++t) tw[t] = hn::IfThenElse(all_four, taps.w[t], tw[t]);
        tap_total = hn::IfThenElse(all_four, one, tap_total);
        V c[4] = {hn::Zero(d), hn::Zero(d), hn::Zero(d), hn::Zero(d)};
        const V inverse = hn::Div(one, tap_total);
        for (int t = 0; t < 4; ++t) {
            const V f = hn::Mul(tw[t], inverse);
            for (int ch = 0; ch < 4; ++ch) c[ch] = hn::Add(c[ch], hn::Mul(f, rgba[t][ch]));
        }
        // Occluded from this node: its weight cut (in float, as the per-ray code divides the float weight).
        const V seen = lane_depth_over_taps(depth, taps.w, edge);
        const M occluded = hn::AndNot(far, hn::Gt(seen, hn::Add(z, edge)));
        // (The divisor is a power of two: multiplying by its inverse gives the quotient's bits.)
        static_assert(depth_rule::occluded_weight_divisor == 64);
        const V cut = hn::PromoteTo(d, hn::Mul(wf, hn::Set(df, 1.0f / 64)));
        const V weight = hn::IfThenElse(occluded, cut, w);
        const M adds = hn::AndNot(hn::And(none, far), use);
        for (int ch = 0; ch < 4; ++ch)
            sum[ch] = hn::IfThenElse(adds, hn::Add(sum[ch], hn::Mul(weight, c[ch])), sum[ch]);
        total = hn::IfThenElse(adds, hn::Add(total, weight), total);
    }
    const M some = hn::Gt(total, hn::Zero(d));
    const V inverse = hn::Div(one, total);
    for (int ch = 0; ch < 4; ++ch) out[ch] = hn::IfThenElse(some, hn::Mul(sum[ch], inverse), sum[ch]);
}

/// RayDepth per lane.
struct LaneDepth {
    V z, front_z, front_weight;
};

/// vote_for per lane: the share of the (2 vote_radius)^2 nodes' vote for a surface at z, the depth behind it, whether
/// any sample voted.
struct LaneVote {
    V share, behind;
    M counted;
};

HWY_INLINE LaneVote lane_vote_for(const Slab& slab, int vote_radius, const LaneCandidates& c, V sigma, V tau, V z,
                                  V edge) {
    const D d;
    const SlabGeometry& g = slab.geometry();
    const V zero = hn::Zero(d), reach = hn::Set(d, double(vote_radius)), far = hn::Set(d, depth_rule::far_z(g));
    const V last_i = hn::Set(d, double(g.ns - 1)), last_k = hn::Set(d, double(g.nt - 1));
    const V lo_u = hn::Set(d, -0.5), hi_u = hn::Set(d, g.nu - 0.5), hi_v = hn::Set(d, g.nv - 0.5);
    V yes = zero, no = zero, largest_no = zero;
    LaneVote v;
    v.behind = far;
    const LanePoint at = lane_point(g, c.ray, z);
    const int side = 2 * vote_radius, first = 1 - vote_radius;
    for (int n = 0; n < side * side; ++n) {
        const V ui = hn::Add(c.i0, hn::Set(d, double(first + n % side)));
        const V uk = hn::Add(c.k0, hn::Set(d, double(first + n / side)));
        const V i = hn::Min(hn::Max(ui, zero), last_i), k = hn::Min(hn::Max(uk, zero), last_k);
        const V node = hn::Mul(hn::Max(zero, hn::Sub(reach, hn::Abs(hn::Sub(ui, sigma)))),
                               hn::Max(zero, hn::Sub(reach, hn::Abs(hn::Sub(uk, tau)))));
        V mu, nu;
        lane_lookup(at, i, k, mu, nu);
        const M inside =
            hn::And(hn::And(hn::Ge(mu, lo_u), hn::Le(mu, hi_u)), hn::And(hn::Ge(nu, lo_u), hn::Le(nu, hi_v)));
        if (hn::AllFalse(d, inside)) continue;
        const LaneTaps taps = lane_taps(g, mu, nu);
        V seen[4];
        LaneTexels(g, i, k, taps).depths(slab, seen);
        for (int t = 0; t < 4; ++t) {
            const V w = hn::Mul(node, taps.w[t]);
            const M on = hn::And(inside, hn::Le(hn::Abs(hn::Sub(seen[t], z)), edge));
            const M against = hn::AndNot(on, hn::AndNot(hn::Gt(seen[t], z), inside)); // farther, or NaN: a miss
            yes = hn::IfThenElse(on, hn::Add(yes, w), yes);
            no = hn::IfThenElse(against, hn::Add(no, w), no);
            const M larger = hn::And(against, hn::Gt(w, largest_no));
            largest_no = hn::IfThenElse(larger, w, largest_no);
            v.behind = hn::IfThenElse(larger, hn::IfThenElse(hn::IsNaN(seen[t]), far, seen[t]), v.behind);
        }
    }
    const V both = hn::Add(yes, no);
    v.counted = hn::Gt(both, zero);
    const V half = hn::Set(d, 0.5);
    const V share =
        hn::Min(hn::Max(hn::Add(half, hn::Mul(reach, hn::Sub(hn::Div(yes, both), half))), zero), hn::Set(d, 1.0));
    v.share = hn::IfThenElseZero(v.counted, share);
    return v;
}

/// Where depth_proxy needs no vote: all eight candidates within one surface (the nearest then), or none known (a miss).
/// `z` gets that depth in those lanes.
HWY_INLINE M lane_depth_without_vote(const SlabGeometry& g, const LaneCandidates& c, V edge, V& z) {
    const D d;
    const V neg_inf = hn::Set(d, -std::numeric_limits<double>::infinity());
    V nearest = neg_inf, farthest = hn::Neg(neg_inf);
    M all = hn::FirstN(d, hn::Lanes(d)), none = all;
    for (int n = 0; n < 4; ++n)
        for (const V x : {c.fixed[n], c.start[n]}) {
            all = hn::AndNot(hn::IsNaN(x), all);
            none = hn::And(hn::IsNaN(x), none);
            nearest = hn::Max(nearest, hn::IfThenElse(hn::IsNaN(x), neg_inf, x));
            farthest = hn::Min(farthest, hn::IfThenElse(hn::IsNaN(x), hn::Neg(neg_inf), x));
        }
    const M inside = hn::And(all, hn::Le(hn::Sub(nearest, farthest), edge));
    z = hn::IfThenElse(inside, nearest, hn::Set(d, depth_rule::far_z(g)));
    return hn::Or(inside, none);
}

/// depth_proxy per lane from its candidates, for rays that lane_depth_without_vote left undecided: the nearest
/// candidate its vote finds there.
HWY_INLINE LaneDepth lane_depth_proxy(const Slab& slab, int vote_radius, const LaneCandidates& c, V sigma, V tau,
                                      V edge) {
    const D d;
    const SlabGeometry& g = slab.geometry();
    const V neg_inf = hn::Set(d, -std::numeric_limits<double>::infinity()), zero = hn::Zero(d);
    // The candidates nearest first (largest z); the unknown ones (NaN) last, as -infinity, and counted out.
    V cand[8];
    V count = zero;
    for (int n = 0; n < 4; ++n) {
        for (const V x : {c.fixed[n], c.start[n]}) {
            count = hn::Add(count, hn::IfThenElseZero(hn::Not(hn::IsNaN(x)), hn::Set(d, 1.0)));
        }
        cand[2 * n] = hn::IfThenElse(hn::IsNaN(c.fixed[n]), neg_inf, c.fixed[n]);
        cand[2 * n + 1] = hn::IfThenElse(hn::IsNaN(c.start[n]), neg_inf, c.start[n]);
    }
    for (int pass = 0; pass < 8; ++pass) // odd-even transposition sort: eight passes sort eight
        for (int b = pass % 2; b + 1 < 8; b += 2) {
            const V hi = hn::Max(cand[b], cand[b + 1]), lo = hn::Min(cand[b], cand[b + 1]);
            cand[b] = hi;
            cand[b + 1] = lo;
        }
    LaneDepth out{hn::Set(d, depth_rule::far_z(g)), zero, zero};
    M open = hn::FirstN(d, hn::Lanes(d)); // lanes whose vote has not decided yet
    V best_share = hn::Set(d, -1.0), best_behind = zero;
    M best_counted = hn::Not(hn::FirstN(d, hn::Lanes(d)));
    const V dedup = hn::Set(d, 1e-9 * g.st_z), half = hn::Set(d, 0.5), one = hn::Set(d, 1.0);
    for (int k = 0; k < 8; ++k) {
        M here = hn::And(open, hn::Gt(count, hn::Set(d, double(k))));
        if (k > 0) here = hn::AndNot(hn::Le(hn::Sub(cand[k - 1], cand[k]), dedup), here);
        if (hn::AllFalse(d, here)) continue;
        // (Lanes not voting here look up depth 0, inside every image, not their -infinity.)
        const LaneVote v = lane_vote_for(slab, vote_radius, c, sigma, tau, hn::IfThenElseZero(here, cand[k]), edge);
        // A winner: the lane is decided.
        const M wins = hn::And(here, hn::Ge(v.share, half));
        if (!hn::AllFalse(d, wins)) {
            V z = cand[k], fw = hn::IfThenElseZero(hn::Gt(hn::Sub(out.front_z, cand[k]), edge), out.front_weight);
            V fz = out.front_z;
            const M split = hn::And(hn::Eq(fw, zero), hn::Lt(v.share, one));
            fz = hn::IfThenElse(split, z, fz);
            fw = hn::IfThenElse(split, v.share, fw);
            z = hn::IfThenElse(split, v.behind, z);
            out.z = hn::IfThenElse(wins, z, out.z);
            out.front_z = hn::IfThenElse(wins, fz, out.front_z);
            out.front_weight = hn::IfThenElse(wins, fw, out.front_weight);
            open = hn::AndNot(wins, open);
        }
        // A loser better supported than the best so far.
        const M better =
            hn::AndNot(wins, hn::And(here, hn::Or(hn::Gt(v.share, out.front_weight), hn::Lt(best_share, zero))));
        out.front_z = hn::IfThenElse(better, cand[k], out.front_z);
        out.front_weight = hn::IfThenElse(better, v.share, out.front_weight);
        best_share = hn::IfThenElse(better, v.share, best_share);
        best_behind = hn::IfThenElse(better, v.behind, best_behind);
        best_counted = hn::Or(hn::And(better, v.counted), hn::AndNot(better, best_counted));
    }
    // No winner: the best supported one, unless it lost to a miss; none at all (no node knows a depth): a miss.
    const M undecided = hn::And(open, hn::Ge(best_share, zero));
    const M unsure = hn::Or(hn::Not(best_counted), hn::Not(hn::Lt(best_behind, hn::Set(d, depth_rule::far_limit(g)))));
    const M take_best = hn::And(undecided, unsure);
    out.z = hn::IfThenElse(take_best, out.front_z, out.z);
    out.front_weight = hn::IfThenElseZero(hn::Not(take_best), out.front_weight);
    return out;
}

/// shade_with_depth per lane, from the candidates of rays that need the vote.
HWY_INLINE void shade_lanes(const Slab& slab, Basis basis, int vote_radius, V sigma, V tau, const LaneCandidates& c,
                            V edge, V rgba[4]) {
    const D d;
    const LaneDepth depth = lane_depth_proxy(slab, vote_radius, c, sigma, tau, edge);
    lane_surface_at(slab, basis, sigma, tau, c.ray, depth.z, hn::FirstN(d, hn::Lanes(d)), rgba);
    const M divided = hn::Gt(depth.front_weight, hn::Zero(d));
    if (hn::AllFalse(d, divided)) return;
    V front[4];
    lane_surface_at(slab, basis, sigma, tau, c.ray, depth.front_z, divided, front);
    for (int ch = 0; ch < 4; ++ch)
        rgba[ch] = hn::IfThenElse(divided, hn::Add(rgba[ch], hn::Mul(depth.front_weight, hn::Sub(front[ch], rgba[ch]))),
                                  rgba[ch]);
}

/// The rounded, packed colours of the first `here` lanes of rgba into out[at[n]], where `take` (bit n) is set.
HWY_INLINE void store_lanes(const V rgba[4], int here, std::uint64_t take, const int* at, std::uint32_t* out) {
    const D d;
    HWY_ALIGN double c[4][most_lanes];
    for (int ch = 0; ch < 4; ++ch) hn::StoreU(rgba[ch], d, c[ch]);
    for (int n = 0; n < here; ++n)
        if (take >> n & 1) out[at[n]] = pack_rgba(rounded_rgba8(Color4{c[0][n], c[1][n], c[2][n], c[3][n]}, {}));
}

/// The rays that need a vote, kept with their candidates until a vector of them is full.
struct VoteQueue {
    static constexpr int fields = 12; ///< sigma, tau, mu, nu, start[4], fixed[4]
    HWY_ALIGN double lane[fields][most_lanes];
    int at[most_lanes];
    int size = 0;
};

/// The depth path's rays a vector at a time: each vector's candidates, then `decided(sigma, tau, c, z, mask, here,
/// at)` for its lanes (bits of `mask`) that need no vote, on depth z; the others queued until a vector of them is full
/// (or the last few, the tail repeating its last ray), then `voted(sigma, tau, c, size, at)`. `at` holds the rays'
/// indices into `hits`. Returns how many rays needed the vote.
template <class Decided, class Voted>
HWY_INLINE int for_each_ray_depth(const Slab& slab, const SlabHit* hits, int count, Decided&& decided, Voted&& voted) {
    const D d;
    const SlabGeometry& g = slab.geometry();
    const int lanes = int(hn::Lanes(d));
    const V edge = hn::Set(d, depth_rule::same_surface * g.st_z);
    const std::uint64_t every = lanes >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << lanes) - 1;
    VoteQueue queue;
    int voted_rays = 0;
    auto vote = [&]() {
        V v[VoteQueue::fields];
        for (int f = 0; f < VoteQueue::fields; ++f) {
            for (int n = queue.size; n < lanes; ++n) queue.lane[f][n] = queue.lane[f][queue.size - 1];
            v[f] = hn::Load(d, queue.lane[f]);
        }
        LaneCandidates c = lane_cell(g, v[0], v[1], v[2], v[3]);
        for (int n = 0; n < 4; ++n) c.start[n] = v[4 + n], c.fixed[n] = v[8 + n];
        voted(v[0], v[1], c, queue.size, queue.at);
        queue.size = 0;
    };
    for (int base = 0; base < count; base += lanes) {
        const int here = std::min(lanes, count - base);
        HWY_ALIGN double ray[4][most_lanes] = {};
        int at[most_lanes];
        for (int n = 0; n < lanes; ++n) {
            const SlabHit& h = hits[base + std::min(n, here - 1)]; // a short tail repeats its last ray
            ray[0][n] = h.sigma, ray[1][n] = h.tau, ray[2][n] = h.mu, ray[3][n] = h.nu;
            at[n] = base + n;
        }
        const V sigma = hn::Load(d, ray[0]), tau = hn::Load(d, ray[1]);
        const LaneCandidates c = lane_candidates(slab, sigma, tau, hn::Load(d, ray[2]), hn::Load(d, ray[3]), edge);
        // Most rays need no vote: done here. The others wait in the queue for a vector of their kind.
        V z;
        const M without_vote = lane_depth_without_vote(g, c, edge, z);
        HWY_ALIGN std::uint8_t bits[8] = {};
        hn::StoreMaskBits(d, without_vote, bits);
        std::uint64_t mask = 0;
        for (int byte = 0; byte < 8; ++byte) mask |= std::uint64_t(bits[byte]) << (8 * byte);
        if (mask & every) decided(sigma, tau, c, z, without_vote, mask, here, at);
        if ((mask & every) == every) continue;
        HWY_ALIGN double cand[8][most_lanes];
        for (int n = 0; n < 4; ++n) {
            hn::Store(c.start[n], d, cand[n]);
            hn::Store(c.fixed[n], d, cand[4 + n]);
        }
        for (int n = 0; n < here; ++n) {
            if (mask >> n & 1) continue;
            for (int f = 0; f < 4; ++f) queue.lane[f][queue.size] = ray[f][n];
            for (int f = 0; f < 8; ++f) queue.lane[4 + f][queue.size] = cand[f][n];
            queue.at[queue.size++] = base + n;
            ++voted_rays;
            if (queue.size == lanes) vote();
        }
    }
    if (queue.size > 0) vote();
    return voted_rays;
}

} // namespace depth_lanes

int ShadeHitsWithDepth(const Slab& slab, Basis basis, int vote_radius, const SlabHit* hits, int count,
                       std::uint32_t* out) {
    if (!slab.has_depth()) {
        for (int n = 0; n < count; ++n)
            out[n] = pack_rgba(rounded_rgba8(shade_with_depth(slab, basis, hits[n], vote_radius), {}));
        return 0;
    }
    using namespace depth_lanes;
    const D d;
    const int lanes = int(hn::Lanes(d));
    const V edge = hn::Set(d, depth_rule::same_surface * slab.geometry().st_z);
    const std::uint64_t every = lanes >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << lanes) - 1;
    return for_each_ray_depth(
        slab, hits, count,
        [&](V sigma, V tau, const LaneCandidates& c, V z, M decided, std::uint64_t mask, int here, const int* at) {
            V rgba[4];
            lane_surface_at(slab, basis, sigma, tau, c.ray, z, decided, rgba);
            store_lanes(rgba, here, mask, at, out);
        },
        [&](V sigma, V tau, const LaneCandidates& c, int size, const int* at) {
            V rgba[4];
            shade_lanes(slab, basis, vote_radius, sigma, tau, c, edge, rgba);
            store_lanes(rgba, size, every, at, out);
        });
}

int DepthsOfHits(const Slab& slab, int vote_radius, const SlabHit* hits, int count, RayDepth* out) {
    if (!slab.has_depth()) {
        for (int n = 0; n < count; ++n) out[n] = RayDepth{};
        return 0;
    }
    using namespace depth_lanes;
    const D d;
    const V edge = hn::Set(d, depth_rule::same_surface * slab.geometry().st_z);
    auto store = [&](const LaneDepth& depth, int here, std::uint64_t take, const int* at) {
        HWY_ALIGN double z[most_lanes], front_z[most_lanes], front_weight[most_lanes];
        hn::Store(depth.z, d, z);
        hn::Store(depth.front_z, d, front_z);
        hn::Store(depth.front_weight, d, front_weight);
        for (int n = 0; n < here; ++n)
            if (take >> n & 1) out[at[n]] = RayDepth{z[n], front_z[n], front_weight[n]};
    };
    return for_each_ray_depth(
        slab, hits, count,
        [&](V, V, const LaneCandidates&, V z, M, std::uint64_t mask, int here, const int* at) {
            store(LaneDepth{z, hn::Zero(d), hn::Zero(d)}, here, mask, at);
        },
        [&](V sigma, V tau, const LaneCandidates& c, int size, const int* at) {
            store(lane_depth_proxy(slab, vote_radius, c, sigma, tau, edge), size, ~std::uint64_t(0), at);
        });
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lumigraph::detail {

HWY_EXPORT(ShadeHitsWithDepth);
HWY_EXPORT(DepthsOfHits);

int shade_hits_with_depth(const Slab& slab, Basis basis, int vote_radius, const SlabHit* hits, int count,
                          std::uint32_t* out) {
    return HWY_DYNAMIC_DISPATCH(ShadeHitsWithDepth)(slab, basis, vote_radius, hits, count, out);
}

int depths_of_hits(const Slab& slab, int vote_radius, const SlabHit* hits, int count, RayDepth* out) {
    return HWY_DYNAMIC_DISPATCH(DepthsOfHits)(slab, vote_radius, hits, count, out);
}

} // namespace lumigraph::detail
#endif

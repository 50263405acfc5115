// SPDX-License-Identifier: MIT
// The depth path's rays inside a surface, a SIMD vector of them at a time, in double precision: every function here is
// the lane-wise twin of one in depth_corrected_reconstruction.cpp, with the same operations in the same order (no
// contraction into fused multiply-adds: ISO C++ mode, -ffp-contract=off), so each lane gets the per-ray code's bits.
// Texels are fetched lane by lane (node images may lie beyond 32-bit offsets); the arithmetic is what the lanes share.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lumigraph/render/cpu/depth_lanes.cpp"
#include <hwy/foreach_target.h> // IWYU pragma: keep

#include <hwy/highway.h>

#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/cpu/depth_lanes.h"
#include "lumigraph/render/cpu/simd_limit.h"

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

/// The lanes' texel offsets within a node image for the four taps, and each lane's node (i, k).
struct LaneTexels {
    HWY_ALIGN double i[most_lanes], k[most_lanes];
    std::size_t at[4][most_lanes];

    LaneTexels(const SlabGeometry& g, V node_i, V node_k, const LaneTaps& t) {
        const D d;
        HWY_ALIGN double j0[most_lanes], j1[most_lanes], l0[most_lanes], l1[most_lanes];
        hn::Store(node_i, d, i);
        hn::Store(node_k, d, k);
        hn::Store(t.j0, d, j0);
        hn::Store(t.j1, d, j1);
        hn::Store(t.l0, d, l0);
        hn::Store(t.l1, d, l1);
        const std::size_t nu = std::size_t(g.nu);
        for (std::size_t n = 0; n < hn::Lanes(d); ++n) {
            const std::size_t r0 = std::size_t(l0[n]) * nu, r1 = std::size_t(l1[n]) * nu;
            at[0][n] = r0 + std::size_t(j0[n]);
            at[1][n] = r0 + std::size_t(j1[n]);
            at[2][n] = r1 + std::size_t(j0[n]);
            at[3][n] = r1 + std::size_t(j1[n]);
        }
    }
    /// The depth samples of the four taps.
    void depths(const Slab& slab, V z[4]) const {
        const D d;
        HWY_ALIGN double out[4][most_lanes];
        for (std::size_t n = 0; n < hn::Lanes(d); ++n) {
            const float* node = slab.node_depth(int(i[n]), int(k[n]));
            for (int t = 0; t < 4; ++t) out[t][n] = node[at[t][n]];
        }
        for (int t = 0; t < 4; ++t) z[t] = hn::LoadU(d, out[t]);
    }
    /// The RGBA channels of the four taps: rgba[t][channel].
    void colours(const Slab& slab, V rgba[4][4]) const {
        const D d;
        HWY_ALIGN double out[4][4][most_lanes];
        for (std::size_t n = 0; n < hn::Lanes(d); ++n) {
            const Rgba8* node = slab.node_image(int(i[n]), int(k[n]));
            for (int t = 0; t < 4; ++t) {
                const Rgba8 p = node[at[t][n]];
                out[t][0][n] = p.r;
                out[t][1][n] = p.g;
                out[t][2][n] = p.b;
                out[t][3][n] = p.a;
            }
        }
        for (int t = 0; t < 4; ++t)
            for (int c = 0; c < 4; ++c) rgba[t][c] = hn::LoadU(d, out[t][c]);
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
};

HWY_INLINE LanePoint lane_point(const SlabGeometry& g, const LaneRay& r, V z) {
    const D d;
    const V st_z = hn::Set(d, g.st_z), f = hn::Div(z, st_z);
    return {hn::Add(r.uv_x, hn::Mul(f, hn::Sub(r.st_x, r.uv_x))), hn::Add(r.uv_y, hn::Mul(f, hn::Sub(r.st_y, r.uv_y))),
            z, hn::Div(st_z, hn::Sub(st_z, z))};
}

/// node_lookup per lane: node (i, k)'s continuous sample indices of p.
HWY_INLINE void lane_lookup(const SlabGeometry& g, const LanePoint& p, V i, V k, V& mu, V& nu) {
    const D d;
    const V nx =
        hn::Add(hn::Set(d, g.st.x0), hn::Div(hn::Mul(i, hn::Set(d, g.st.width())), hn::Set(d, double(g.ns - 1))));
    const V ny =
        hn::Add(hn::Set(d, g.st.y0), hn::Div(hn::Mul(k, hn::Set(d, g.st.height())), hn::Set(d, double(g.nt - 1))));
    const M on_uv = hn::Eq(p.z, hn::Zero(d));
    const V x = hn::IfThenElse(on_uv, p.x, hn::Add(nx, hn::Mul(p.k, hn::Sub(p.x, nx))));
    const V y = hn::IfThenElse(on_uv, p.y, hn::Add(ny, hn::Mul(p.k, hn::Sub(p.y, ny))));
    const V half = hn::Set(d, 0.5);
    mu = hn::Sub(hn::Mul(hn::Div(hn::Sub(x, hn::Set(d, g.uv.x0)), hn::Set(d, g.uv.width())), hn::Set(d, double(g.nu))),
                 half);
    nu = hn::Sub(hn::Mul(hn::Div(hn::Sub(y, hn::Set(d, g.uv.y0)), hn::Set(d, g.uv.height())), hn::Set(d, double(g.nv))),
                 half);
}

/// node_fixed_point per lane, for node (i, k) of each lane from `start`.
HWY_INLINE V lane_fixed_point(const Slab& slab, const LaneRay& r, V i, V k, V start, V edge) {
    const D d;
    const SlabGeometry& g = slab.geometry();
    const V tolerance = hn::Set(d, depth_rule::fixed_point_tolerance * g.st_z);
    auto depth_seen = [&](V z) {
        V mu, nu;
        lane_lookup(g, lane_point(g, r, z), i, k, mu, nu);
        const LaneTaps t = lane_taps(g, mu, nu);
        V seen[4];
        LaneTexels(g, i, k, t).depths(slab, seen);
        return lane_depth_over_taps(seen, t.w, edge);
    };
    V z = start, result = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
    M active = hn::Not(hn::IsNaN(z));
    for (int step = 0; step < depth_rule::fixed_point_steps && !hn::AllFalse(d, active); ++step) {
        const V next = depth_seen(hn::IfThenElseZero(active, z)); // (finished lanes look up somewhere harmless)
        const M done = hn::And(active, hn::Le(hn::Abs(hn::Sub(next, z)), tolerance));
        result = hn::IfThenElse(done, next, result);
        active = hn::AndNot(done, active);
        z = hn::IfThenElse(active, next, z);
        active = hn::AndNot(hn::IsNaN(z), active);
    }
    if (!hn::AllFalse(d, active)) {
        const V seen = depth_seen(hn::IfThenElseZero(active, z));
        result = hn::IfThenElse(hn::And(active, hn::Le(hn::Abs(hn::Sub(seen, z)), edge)), z, result);
    }
    return result;
}

/// The lanes' rays: their colours (surface_at on the surface the four nodes agree on) where `inside` is set, which
/// says where depth_proxy would take that surface without a vote.
struct LaneShade {
    M inside;
    V rgba[4];
};

HWY_INLINE LaneShade shade_lanes(const Slab& slab, Basis basis, V sigma, V tau, V mu, V nu) {
    const D d;
    const SlabGeometry& g = slab.geometry();
    const V edge = hn::Set(d, depth_rule::same_surface * g.st_z);
    const LaneRay r = lane_ray(g, sigma, tau, mu, nu);
    const V i0 = hn::Min(hn::Max(hn::Floor(sigma), hn::Zero(d)), hn::Set(d, double(g.ns - 2)));
    const V k0 = hn::Min(hn::Max(hn::Floor(tau), hn::Zero(d)), hn::Set(d, double(g.nt - 2)));
    const V one = hn::Set(d, 1.0);

    // depth_proxy's candidates, and whether they take its first branch (all eight known, within one surface).
    const LaneTaps at_ray = lane_taps(g, mu, nu);
    LaneShade out;
    out.inside = hn::FirstN(d, hn::Lanes(d));
    V nearest = hn::Set(d, -std::numeric_limits<double>::infinity()), farthest = hn::Neg(nearest);
    for (int n = 0; n < 4; ++n) {
        const V i = n % 2 ? hn::Add(i0, one) : i0, k = n / 2 ? hn::Add(k0, one) : k0;
        V z[4];
        LaneTexels(g, i, k, at_ray).depths(slab, z);
        const V start = lane_depth_over_taps(z, at_ray.w, edge);
        const V fixed = lane_fixed_point(slab, r, i, k, start, edge);
        out.inside = hn::AndNot(hn::Or(hn::IsNaN(start), hn::IsNaN(fixed)), out.inside);
        nearest = hn::Max(nearest, hn::Max(start, fixed));
        farthest = hn::Min(farthest, hn::Min(start, fixed));
    }
    out.inside = hn::And(out.inside, hn::Le(hn::Sub(nearest, farthest), edge));
    if (hn::AllFalse(d, out.inside)) return out;

    // surface_at(nearest): the basis's nodes per lane, each looked up on the surface.
    const V z = nearest;
    const M far = hn::Lt(z, hn::Set(d, depth_rule::far_limit(g)));
    const hn::Rebind<float, D> df;
    HWY_ALIGN double node_i[max_basis_nodes][most_lanes], node_k[max_basis_nodes][most_lanes];
    HWY_ALIGN float node_w[max_basis_nodes][most_lanes];
    HWY_ALIGN double lane_sigma[most_lanes], lane_tau[most_lanes];
    hn::Store(sigma, d, lane_sigma);
    hn::Store(tau, d, lane_tau);
    int count = 0;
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
        const M use = hn::And(out.inside, hn::Ne(w, hn::Zero(d)));
        if (hn::AllFalse(d, use)) continue;
        const V i = hn::LoadU(d, node_i[j]), k = hn::LoadU(d, node_k[j]);
        V node_mu, node_nu;
        lane_lookup(g, at, i, k, node_mu, node_nu);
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
        for (int t = 0; t < 4; ++t) {
            const V f = hn::Div(tw[t], tap_total);
            for (int ch = 0; ch < 4; ++ch) c[ch] = hn::Add(c[ch], hn::Mul(f, rgba[t][ch]));
        }
        // Occluded from this node: its weight cut (in float, as the per-ray code divides the float weight).
        const V seen = lane_depth_over_taps(depth, taps.w, edge);
        const M occluded = hn::AndNot(far, hn::Gt(seen, hn::Add(z, edge)));
        const V cut = hn::PromoteTo(d, hn::Div(wf, hn::Set(df, depth_rule::occluded_weight_divisor)));
        const V weight = hn::IfThenElse(occluded, cut, w);
        const M adds = hn::AndNot(hn::And(none, far), use);
        for (int ch = 0; ch < 4; ++ch)
            sum[ch] = hn::IfThenElse(adds, hn::Add(sum[ch], hn::Mul(weight, c[ch])), sum[ch]);
        total = hn::IfThenElse(adds, hn::Add(total, weight), total);
    }
    const M some = hn::Gt(total, hn::Zero(d));
    for (int ch = 0; ch < 4; ++ch) out.rgba[ch] = hn::IfThenElse(some, hn::Div(sum[ch], total), sum[ch]);
    return out;
}

} // namespace depth_lanes

int ShadeHitsWithDepth(const Slab& slab, Basis basis, const SlabHit* hits, int count, std::uint32_t* out) {
    auto per_ray = [&](int n) { out[n] = pack_rgba(rounded_rgba8(shade_with_depth(slab, basis, hits[n]), {})); };
    if (!slab.has_depth()) {
        for (int n = 0; n < count; ++n) per_ray(n);
        return 0;
    }
    using namespace depth_lanes;
    const D d;
    const int lanes = int(hn::Lanes(d));
    int in_lanes = 0;
    for (int base = 0; base < count; base += lanes) {
        const int here = std::min(lanes, count - base);
        HWY_ALIGN double sigma[most_lanes], tau[most_lanes], mu[most_lanes], nu[most_lanes];
        for (int n = 0; n < lanes; ++n) {
            const SlabHit& h = hits[base + std::min(n, here - 1)]; // a short tail repeats its last ray
            sigma[n] = h.sigma, tau[n] = h.tau, mu[n] = h.mu, nu[n] = h.nu;
        }
        const LaneShade s =
            shade_lanes(slab, basis, hn::Load(d, sigma), hn::Load(d, tau), hn::Load(d, mu), hn::Load(d, nu));
        HWY_ALIGN double rgba[4][most_lanes];
        for (int ch = 0; ch < 4; ++ch) hn::StoreU(s.rgba[ch], d, rgba[ch]);
        HWY_ALIGN std::uint8_t inside[most_lanes > 8 ? most_lanes : 8];
        hn::StoreMaskBits(d, s.inside, inside);
        for (int n = 0; n < here; ++n) {
            if (inside[n / 8] >> (n % 8) & 1) {
                out[base + n] = pack_rgba(rounded_rgba8(Color4{rgba[0][n], rgba[1][n], rgba[2][n], rgba[3][n]}, {}));
                ++in_lanes;
            } else {
                per_ray(base + n);
            }
        }
    }
    return in_lanes;
}

const char* DepthTargetName() {
    return hwy::TargetName(HWY_TARGET);
}

} // namespace lumigraph::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lumigraph::detail {

HWY_EXPORT(ShadeHitsWithDepth);
HWY_EXPORT(DepthTargetName);

int shade_hits_with_depth(const Slab& slab, Basis basis, const SlabHit* hits, int count, std::uint32_t* out) {
    return HWY_DYNAMIC_DISPATCH(ShadeHitsWithDepth)(slab, basis, hits, count, out);
}

const char* depth_simd_target() {
    apply_simd_limit_from_environment();
    return HWY_DYNAMIC_DISPATCH(DepthTargetName)();
}

} // namespace lumigraph::detail
#endif

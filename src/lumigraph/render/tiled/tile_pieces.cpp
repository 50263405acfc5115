// SPDX-License-Identifier: MIT
// The tile pieces a frame draws, computed without GL.
#include "lumigraph/render/tiled/tile_pieces.h"

#include "lumigraph/lightfield/aperture_kernel.h"
#include "lumigraph/render/slab_ray_setup.h"
#include "lumigraph/render/slab_rule.h"
#include "lumigraph/render/visible_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lumigraph {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
/// Enlargement of every interval, in node or sample index units: keeps pixels exactly on an edge inside some piece.
constexpr double pad = 1e-3;

struct Interval {
    double lo = -inf, hi = inf;
    Interval operator&(const Interval& o) const { return {std::max(lo, o.lo), std::min(hi, o.hi)}; }
    bool empty() const { return !(lo <= hi); }
    Interval padded() const { return {lo - pad, hi + pad}; }
};

/// One axis of a slab as seen from the eye: continuous node index <-> continuous sample index along the ray.
struct AxisMap {
    double st0, st_step; ///< s = st0 + sigma * st_step
    double uv0, uv_step; ///< u = uv0 + (mu + 0.5) * uv_step
    double eye, scale;   ///< u - eye = (s - eye) * scale, scale = E.z / (E.z - d) > 1
    double mu_of_sigma(double sigma) const {
        return (eye + (st0 + sigma * st_step - eye) * scale - uv0) / uv_step - 0.5;
    }
    double sigma_of_mu(double mu) const {
        if (std::isinf(mu)) return mu;
        return (eye + (uv0 + (mu + 0.5) * uv_step - eye) / scale - st0) / st_step;
    }
};

/// One node's UV lookup through the camera's lens (slab_ray_setup.h): mu_node = a + b * mu of the ray's own mu.
struct LensMap {
    double a = 0, b = 1;
    double of(double mu) const { return a + b * mu; }
    /// The ray's mu whose node lookup is mu_node; +-infinity where b = 0 (every ray reads the same texel).
    double inverse(double mu_node) const {
        if (std::isinf(mu_node)) return b < 0 ? -mu_node : mu_node;
        if (b == 0) return mu_node > a ? inf : -inf;
        return (mu_node - a) / b;
    }
};

/// An interval from two ends in either order.
Interval ordered(double x, double y) {
    return {std::min(x, y), std::max(x, y)};
}

/// Lower sample index of the bilinear footprint at mu, clamped as rt clamps it.
int footprint_of(double mu, int n) {
    const double m = std::clamp(mu, 0.0, double(n - 1));
    return std::min(int(std::floor(m)), std::max(n - 2, 0));
}

using Polygon = std::vector<std::array<double, 2>>;

/// Sutherland-Hodgman: keeps the part of `p` where a * sigma + b * tau <= c.
Polygon clip(const Polygon& p, double a, double b, double c) {
    Polygon out;
    for (std::size_t n = 0; n < p.size(); ++n) {
        const auto &P = p[n], &Q = p[(n + 1) % p.size()];
        const double fp = a * P[0] + b * P[1] - c, fq = a * Q[0] + b * Q[1] - c;
        if (fp <= 0) out.push_back(P);
        if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) {
            const double t = fp / (fp - fq);
            out.push_back({P[0] + t * (Q[0] - P[0]), P[1] + t * (Q[1] - P[1])});
        }
    }
    return out;
}

/// Fills the piece of node (i, k) of slab si and tile (tx, ty) with polygon `poly`.
TilePiece make_piece(const TileLayout& layout, int si, int i, int k, int tx, int ty, bool on_uv, const Polygon& poly) {
    const TileGrid &ug = layout.u_grid(si), &vg = layout.v_grid(si);
    TilePiece p;
    p.slab = si, p.i = i, p.k = k, p.tx = tx, p.ty = ty;
    p.tile = layout.tile_id(si, i, k, tx, ty);
    p.own_texels = std::int64_t(ug.own_end(tx) - ug.begin(tx)) * (vg.own_end(ty) - vg.begin(ty));
    p.stored_x0 = ug.begin(tx);
    p.stored_y0 = vg.begin(ty);
    p.stored_w = ug.stored_end(tx) - ug.begin(tx);
    p.stored_h = vg.stored_end(ty) - vg.begin(ty);
    p.on_uv = on_uv;
    p.vertex_count = int(poly.size());
    for (std::size_t n = 0; n < poly.size(); ++n) p.polygon[n] = poly[n];
    return p;
}

/// The range of the rays' own mu whose node lookup (through the lens) falls in the footprints tile tx owns.
Interval owned_mu(const TileGrid& grid, int tx, const LensMap& lens) {
    return ordered(lens.inverse(tx == 0 ? -inf : grid.begin(tx)),
                   lens.inverse(tx == grid.count - 1 ? inf : grid.begin(tx + 1)));
}

/// One axis of a slab for an eye on or below its ST plane: the ray's continuous node index as an affine function of
/// its own sample index, sigma = a + b * mu (b = 0 with the eye on the ST plane: every line crosses it at the eye).
struct UvAxis {
    double a = 0, b = 0;
    /// The mu whose rays have sigma in [lo, hi]: everything or nothing where b = 0.
    Interval mu_of(double lo, double hi) const {
        if (b == 0) return a >= lo && a <= hi ? Interval{} : Interval{inf, -inf};
        return ordered((lo - a) / b, (hi - a) / b);
    }
};

/// UvAxis from the slab's spacing: S = E + (U - E) f with f = (E.z - d) / E.z, U = uv0 + (mu + 0.5) uv_step.
UvAxis uv_axis(double st0, double st_step, double uv0, double uv_step, double eye, double f) {
    return {(eye + (uv0 + 0.5 * uv_step - eye) * f - st0) / st_step, f * uv_step / st_step};
}

/// The pieces of slab si for an eye on or below its ST plane (eye.z in (0, d]), as polygons on the UV plane: the same
/// nodes and tiles the rays need, found from the rays' UV points instead of their ST points.
void add_uv_plane_pieces(const SlabGeometry& g, const Camera& c, const SlabRaySetup& lens, double radius,
                         const TileLayout& layout, int si, const std::vector<std::vector<int>>& assignment, int pipe,
                         Basis basis, std::vector<TilePiece>& pieces) {
    const double f = (c.eye.z - g.st_z) / c.eye.z;
    const UvAxis ax = uv_axis(g.st.x0, g.st.width() / (g.ns - 1), g.uv.x0, g.uv.width() / g.nu, c.eye.x, f);
    const UvAxis ay = uv_axis(g.st.y0, g.st.height() / (g.nt - 1), g.uv.y0, g.uv.height() / g.nv, c.eye.y, f);
    const Rect visible = visible_uv_region(g, c, 0.0);
    Interval vm{g.mu_of(visible.x0), g.mu_of(visible.x1)}, vn{g.nu_of(visible.y0), g.nu_of(visible.y1)};
    if (vm.empty() || vn.empty()) return;
    vm = vm.padded();
    vn = vn.padded();
    const TileGrid &ug = layout.u_grid(si), &vg = layout.v_grid(si);
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            if (pipe >= 0 && assignment[si][std::size_t(k) * g.ns + i] != pipe) continue;
            const Interval rm = ax.mu_of(i - radius - pad, i + radius + pad) & vm;
            const Interval rn = ay.mu_of(k - radius - pad, k + radius + pad) & vn;
            if (rm.empty() || rn.empty()) continue;
            const LensMap lu{lens.lens ? lens.lens_mu_a + double(lens.lens_mu_node) * i : 0.0,
                             lens.lens ? double(lens.lens_mu_b) : 1.0};
            const LensMap lv{lens.lens ? lens.lens_nu_a + double(lens.lens_nu_node) * k : 0.0,
                             lens.lens ? double(lens.lens_nu_b) : 1.0};
            const int ua = ug.tile_of(footprint_of(lu.of(rm.lo), g.nu)),
                      ub = ug.tile_of(footprint_of(lu.of(rm.hi), g.nu));
            const int va = vg.tile_of(footprint_of(lv.of(rn.lo), g.nv)),
                      vb = vg.tile_of(footprint_of(lv.of(rn.hi), g.nv));
            for (int ty = std::min(va, vb); ty <= std::max(va, vb); ++ty)
                for (int tx = std::min(ua, ub); tx <= std::max(ua, ub); ++tx) {
                    const Interval pm = rm & owned_mu(ug, tx, lu).padded(), pn = rn & owned_mu(vg, ty, lv).padded();
                    if (pm.empty() || pn.empty()) continue;
                    Polygon poly{{pm.lo, pn.lo}, {pm.hi, pn.lo}, {pm.hi, pn.hi}, {pm.lo, pn.hi}};
                    if (basis == Basis::linear && !lens.lens) {
                        // |(sigma - i) - (tau - k)| <= 1 with sigma and tau affine in mu and nu.
                        poly = clip(poly, ax.b, -ay.b, i - k + 1 + pad - ax.a + ay.a);
                        poly = clip(poly, -ax.b, ay.b, k - i + 1 + pad + ax.a - ay.a);
                        if (poly.size() < 3) continue;
                    }
                    pieces.push_back(make_piece(layout, si, i, k, tx, ty, true, poly));
                }
        }
}

} // namespace

std::vector<TilePiece> visible_tile_pieces(const std::vector<SlabGeometry>& slabs, const TileLayout& layout,
                                           const Camera& camera, Basis basis,
                                           const std::vector<std::vector<int>>& assignment, int pipe) {
    std::vector<TilePiece> pieces;
    for (int si = 0; si < int(slabs.size()); ++si) {
        const SlabGeometry& g = slabs[si];
        const Camera c = slab_camera(g, camera);
        if (!eye_can_see_slab(g, c.eye)) continue;
        // The support widened by the aperture; through a lens each node reads its own UV point (slab_ray_setup.h).
        const SlabRaySetup lens = make_slab_ray_setup(g, camera);
        const double radius = basis_radius(basis) * lens.aperture_scale;
        if (!eye_beyond_st(g, c.eye)) {
            add_uv_plane_pieces(g, c, lens, radius, layout, si, assignment, pipe, basis, pieces);
            continue;
        }
        const double scale = c.eye.z / (c.eye.z - g.st_z);
        const AxisMap ax{g.st.x0, g.st.width() / (g.ns - 1), g.uv.x0, g.uv.width() / g.nu, c.eye.x, scale};
        const AxisMap ay{g.st.y0, g.st.height() / (g.nt - 1), g.uv.y0, g.uv.height() / g.nv, c.eye.y, scale};

        // Visible part of the ST grid, in node indices; the film's edges, so that every pixel's support is drawn.
        const Rect visible = visible_st_region(g, c, 0.0);
        Interval vs{g.sigma_of(visible.x0), g.sigma_of(visible.x1)}, vt{g.tau_of(visible.y0), g.tau_of(visible.y1)};
        if (vs.empty() || vt.empty()) continue;
        vs = vs.padded();
        vt = vt.padded();

        const TileGrid &ug = layout.u_grid(si), &vg = layout.v_grid(si);
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) {
                if (pipe >= 0 && assignment[si][std::size_t(k) * g.ns + i] != pipe) continue;
                const Interval rs = Interval{i - radius - pad, i + radius + pad} & vs;
                const Interval rt = Interval{k - radius - pad, k + radius + pad} & vt;
                if (rs.empty() || rt.empty()) continue;
                const LensMap lu{lens.lens ? lens.lens_mu_a + double(lens.lens_mu_node) * i : 0.0,
                                 lens.lens ? double(lens.lens_mu_b) : 1.0};
                const LensMap lv{lens.lens ? lens.lens_nu_a + double(lens.lens_nu_node) * k : 0.0,
                                 lens.lens ? double(lens.lens_nu_b) : 1.0};
                const int ua = ug.tile_of(footprint_of(lu.of(ax.mu_of_sigma(rs.lo)), g.nu));
                const int ub = ug.tile_of(footprint_of(lu.of(ax.mu_of_sigma(rs.hi)), g.nu));
                const int va = vg.tile_of(footprint_of(lv.of(ay.mu_of_sigma(rt.lo)), g.nv));
                const int vb = vg.tile_of(footprint_of(lv.of(ay.mu_of_sigma(rt.hi)), g.nv));
                const int tx0 = std::min(ua, ub), tx1 = std::max(ua, ub), ty0 = std::min(va, vb),
                          ty1 = std::max(va, vb);
                for (int ty = ty0; ty <= ty1; ++ty)
                    for (int tx = tx0; tx <= tx1; ++tx) {
                        // The node indices whose footprints this tile owns.
                        const Interval ts =
                            ordered(ax.sigma_of_mu(owned_mu(ug, tx, lu).lo), ax.sigma_of_mu(owned_mu(ug, tx, lu).hi));
                        const Interval tt =
                            ordered(ay.sigma_of_mu(owned_mu(vg, ty, lv).lo), ay.sigma_of_mu(owned_mu(vg, ty, lv).hi));
                        const Interval ps = rs & ts.padded(), pt = rt & tt.padded();
                        if (ps.empty() || pt.empty()) continue;
                        Polygon poly{{ps.lo, pt.lo}, {ps.hi, pt.lo}, {ps.hi, pt.hi}, {ps.lo, pt.hi}};
                        if (basis == Basis::linear && !lens.lens) {
                            // The hexagon of the six triangles around the node: |(sigma - i) - (tau - k)| <= 1.
                            poly = clip(poly, 1, -1, i - k + 1 + pad);
                            poly = clip(poly, -1, 1, k - i + 1 + pad);
                            if (poly.size() < 3) continue;
                        }
                        pieces.push_back(make_piece(layout, si, i, k, tx, ty, false, poly));
                    }
            }
    }
    return pieces;
}

} // namespace lumigraph

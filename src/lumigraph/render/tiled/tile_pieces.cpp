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

/// One axis of the plane a slab's pieces lie on, in its continuous index x: sigma on the ST plane (an eye beyond it),
/// the ray's own mu on the UV plane (an eye on or below it). The ray's node index there is sigma = a + b x (b = 0 with
/// the eye on the ST plane: every line crosses that plane at the eye).
struct PieceAxis {
    bool on_uv = false;
    AxisMap map{}; ///< (ST plane) the ray's mu from its sigma and back
    double a = 0, b = 1;

    double ray_mu(double x) const { return on_uv ? x : map.mu_of_sigma(x); }
    double x_of_ray_mu(double mu) const { return on_uv ? mu : map.sigma_of_mu(mu); }
    /// The x whose rays have sigma in [lo, hi]: everything or nothing where b = 0.
    Interval support(double lo, double hi) const {
        if (b == 0) return a >= lo && a <= hi ? Interval{} : Interval{inf, -inf};
        return ordered((lo - a) / b, (hi - a) / b);
    }
};

/// One axis of a slab's piece plane: st0, st_step, uv0, uv_step and eye (slab space) along that axis, eye_z the eye's
/// height and d the ST plane's.
PieceAxis piece_axis(bool on_uv, double st0, double st_step, double uv0, double uv_step, double eye, double eye_z,
                     double d) {
    PieceAxis p;
    p.on_uv = on_uv;
    if (!on_uv) {
        p.map = {st0, st_step, uv0, uv_step, eye, eye_z / (eye_z - d)};
        return p;
    }
    // S = E + (U - E) f with f = (E.z - d) / E.z <= 0, U = uv0 + (mu + 0.5) uv_step.
    const double f = (eye_z - d) / eye_z;
    p.a = (eye + (uv0 + 0.5 * uv_step - eye) * f - st0) / st_step;
    p.b = f * uv_step / st_step;
    return p;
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
        // Beyond the ST plane the pieces lie on it; on it or below, its points are at or behind the eye, and the
        // same lines are drawn where they cross the UV plane.
        const bool on_uv = !eye_beyond_st(g, c.eye);
        const PieceAxis ax = piece_axis(on_uv, g.st.x0, g.st.width() / (g.ns - 1), g.uv.x0, g.uv.width() / g.nu,
                                        c.eye.x, c.eye.z, g.st_z);
        const PieceAxis ay = piece_axis(on_uv, g.st.y0, g.st.height() / (g.nt - 1), g.uv.y0, g.uv.height() / g.nv,
                                        c.eye.y, c.eye.z, g.st_z);

        // The visible part of the plane, in its indices; the film's edges, so that every pixel's support is drawn.
        Interval vx, vy;
        if (on_uv) {
            const Rect visible = visible_uv_region(g, c, 0.0);
            vx = {g.mu_of(visible.x0), g.mu_of(visible.x1)};
            vy = {g.nu_of(visible.y0), g.nu_of(visible.y1)};
        } else {
            const Rect visible = visible_st_region(g, c, 0.0);
            vx = {g.sigma_of(visible.x0), g.sigma_of(visible.x1)};
            vy = {g.tau_of(visible.y0), g.tau_of(visible.y1)};
        }
        if (vx.empty() || vy.empty()) continue;
        vx = vx.padded();
        vy = vy.padded();

        const TileGrid &ug = layout.u_grid(si), &vg = layout.v_grid(si);
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) {
                if (pipe >= 0 && assignment[si][std::size_t(k) * g.ns + i] != pipe) continue;
                const Interval rx = ax.support(i - radius - pad, i + radius + pad) & vx;
                const Interval ry = ay.support(k - radius - pad, k + radius + pad) & vy;
                if (rx.empty() || ry.empty()) continue;
                const LensMap lu{lens.lens ? lens.lens_mu_a + double(lens.lens_mu_node) * i : 0.0,
                                 lens.lens ? double(lens.lens_mu_b) : 1.0};
                const LensMap lv{lens.lens ? lens.lens_nu_a + double(lens.lens_nu_node) * k : 0.0,
                                 lens.lens ? double(lens.lens_nu_b) : 1.0};
                const int ua = ug.tile_of(footprint_of(lu.of(ax.ray_mu(rx.lo)), g.nu));
                const int ub = ug.tile_of(footprint_of(lu.of(ax.ray_mu(rx.hi)), g.nu));
                const int va = vg.tile_of(footprint_of(lv.of(ay.ray_mu(ry.lo)), g.nv));
                const int vb = vg.tile_of(footprint_of(lv.of(ay.ray_mu(ry.hi)), g.nv));
                for (int ty = std::min(va, vb); ty <= std::max(va, vb); ++ty)
                    for (int tx = std::min(ua, ub); tx <= std::max(ua, ub); ++tx) {
                        // The part of the plane whose footprints this tile owns.
                        const Interval owned_u = owned_mu(ug, tx, lu), owned_v = owned_mu(vg, ty, lv);
                        const Interval tx_range = ordered(ax.x_of_ray_mu(owned_u.lo), ax.x_of_ray_mu(owned_u.hi));
                        const Interval ty_range = ordered(ay.x_of_ray_mu(owned_v.lo), ay.x_of_ray_mu(owned_v.hi));
                        const Interval px = rx & tx_range.padded(), py = ry & ty_range.padded();
                        if (px.empty() || py.empty()) continue;
                        Polygon poly{{px.lo, py.lo}, {px.hi, py.lo}, {px.hi, py.hi}, {px.lo, py.hi}};
                        if (basis == Basis::linear && !lens.lens) {
                            // The hexagon of the six triangles around the node, |(sigma - i) - (tau - k)| <= 1, with
                            // sigma and tau affine in the plane's indices.
                            poly = clip(poly, ax.b, -ay.b, i - k + 1 + pad - ax.a + ay.a);
                            poly = clip(poly, -ax.b, ay.b, k - i + 1 + pad + ax.a - ay.a);
                            if (poly.size() < 3) continue;
                        }
                        pieces.push_back(make_piece(layout, si, i, k, tx, ty, on_uv, poly));
                    }
            }
    }
    return pieces;
}

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// Per-frame set-up of the shear-warp method: contributing ST region, intermediate resolution and the warp's mapping.
#include "lumigraph/render/cpu/sw_frame.h"

#include "lumigraph/render/slab_rule.h"
#include "lumigraph/render/visible_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lumigraph::detail {
namespace {

/// Smallest singular value of the 2x2 matrix with columns (a, c) and (b, d).
double smallest_singular_value(double a, double b, double c, double d) {
    const double t = a * a + b * b + c * c + d * d, det = a * d - b * c;
    return std::sqrt(std::max(0.0, 0.5 * (t - std::sqrt(std::max(0.0, t * t - 4 * det * det)))));
}

/// The finest footprint (ST distance per film pixel, smallest singular value of d(ST)/d(pixel)) over film positions
/// on a 17x17 grid whose rays meet the ST plane inside `region`; 0 if none does. (The scale of a projective map varies
/// smoothly and monotonically across the film: a coarse grid with the film's edges and corners finds its finest.)
double finest_footprint(const Camera& c, double st_z, const Rect& region) {
    constexpr int n = 17;
    double finest = std::numeric_limits<double>::infinity();
    for (int b = 0; b < n; ++b)
        for (int a = 0; a < n; ++a) {
            const double px = 0.5 + (c.width - 1) * double(a) / (n - 1);
            const double py = 0.5 + (c.height - 1) * double(b) / (n - 1);
            const Vec3 r = c.ray_direction(px, py);
            if (!(r.z < 0)) continue;
            const double t = (st_z - c.eye.z) / r.z;
            const double sx = c.eye.x + t * r.x, sy = c.eye.y + t * r.y;
            if (sx < region.x0 || sx > region.x1 || sy < region.y0 || sy > region.y1) continue;
            // P = E + t R with t = (d - E.z) / R.z: dP/dx = t (X - R X.z / R.z), likewise for y.
            const Vec3 jx = t * (c.film_x - r * (c.film_x.z / r.z));
            const Vec3 jy = t * (c.film_y - r * (c.film_y.z / r.z));
            finest = std::min(finest, smallest_singular_value(jx.x, jy.x, jx.y, jy.y));
        }
    return std::isfinite(finest) ? finest : 0.0;
}

/// Lays one axis of the intermediate grid over [lo, hi] (ST coordinates). `k` maps ST to UV about the eye's coordinate
/// `e` (U = e + k (S - e)); `uv0`, `uv_scale` give mu = (U - uv0) uv_scale - 0.5; `st0`, `st_scale` give
/// sigma = (S - st0) st_scale. Texel 0 is placed where mu is an integer, so at one texel per UV sample the intermediate
/// samples the UV texel centres (where the bilinear UV reconstruction has its knots).
struct Axis {
    int count = 0;
    double origin = 0, pitch = 0;
    float sigma_a = 0, sigma_b = 0, mu_a = 0, mu_b = 0;
};
Axis lay_axis(double lo, double hi, double pitch, double k, double e, double uv0, double uv_scale, double st0,
              double st_scale) {
    auto mu_of = [&](double s) { return (e + k * (s - e) - uv0) * uv_scale - 0.5; };
    auto st_of = [&](double mu) { return e + ((mu + 0.5) / uv_scale + uv0 - e) / k; };
    Axis a;
    for (int attempt = 0; attempt < 2; ++attempt) {
        const double step = k * pitch * uv_scale; // mu per texel
        const double first = std::floor(mu_of(lo) - sw_margin_texels * step);
        const double span = (mu_of(hi) - first) / step;
        a.count = int(std::ceil(std::min(span, double(sw_max_intermediate_side)))) + sw_margin_texels + 1;
        a.origin = st_of(first);
        a.pitch = pitch;
        a.sigma_a = float((a.origin - st0) * st_scale);
        a.sigma_b = float(pitch * st_scale);
        a.mu_a = float(first);
        a.mu_b = float(step);
        if (a.count <= sw_max_intermediate_side) break;
        pitch = (hi - lo) / (sw_max_intermediate_side - 4 * sw_margin_texels - 2);
    }
    a.count = std::min(a.count, sw_max_intermediate_side);
    return a;
}

} // namespace

SwFrame make_sw_frame(const LightField& lf, const Camera& camera, Basis basis, std::uint32_t background, double scale) {
    SwFrame f;
    f.rt = make_rt_frame(lf, camera, basis, background);
    for (const Slab& slab : lf.slabs()) {
        const SlabGeometry& g = slab.geometry();
        const Camera c = slab_camera(g, camera);
        SwSlabSetup w;
        const Vec3 e = c.eye;
        const double d = g.st_z;
        if (!eye_can_see_slab(g, e)) {
            f.slabs.push_back(w);
            continue;
        }
        // The ST point S of a ray from E meets the UV plane at U = E + k (S - E), k = E.z / (E.z - d) > 1.
        const double k = e.z / (e.z - d);
        // The visible ST region; the corner pixel centres bound the frustum (the margin covers the rest).
        Rect r = visible_st_region(g, c, 0.5);
        w.region = r;
        // An empty region still gets a minimal grid: a ray that float rounding lets in samples a sensible texel.
        if (r.x0 > r.x1) r.x0 = r.x1 = std::clamp(0.5 * (r.x0 + r.x1), g.st.x0, g.st.x1);
        if (r.y0 > r.y1) r.y0 = r.y1 = std::clamp(0.5 * (r.y0 + r.y1), g.st.y0, g.st.y1);

        // Resolution: the UV sample pitch seen on the ST plane, or the finest film-pixel footprint where that is
        // coarser (minification), divided by --sw-scale. See docs/architecture.md, "sw".
        w.footprint = finest_footprint(c, d, w.region);
        const double texel_x = g.uv.width() / g.nu / k, texel_y = g.uv.height() / g.nv / k;
        const double pitch_x = std::max(w.footprint, texel_x) / scale, pitch_y = std::max(w.footprint, texel_y) / scale;
        const Axis ax =
            lay_axis(r.x0, r.x1, pitch_x, k, e.x, g.uv.x0, g.nu / g.uv.width(), g.st.x0, (g.ns - 1) / g.st.width());
        const Axis ay =
            lay_axis(r.y0, r.y1, pitch_y, k, e.y, g.uv.y0, g.nv / g.uv.height(), g.st.y0, (g.nt - 1) / g.st.height());
        w.width = ax.count;
        w.height = ay.count;
        w.origin_x = ax.origin;
        w.origin_y = ay.origin;
        w.pitch_x = ax.pitch;
        w.pitch_y = ay.pitch;
        w.sigma_a = ax.sigma_a;
        w.sigma_b = ax.sigma_b;
        w.mu_a = ax.mu_a;
        w.mu_b = ax.mu_b;
        w.tau_a = ay.sigma_a;
        w.tau_b = ay.sigma_b;
        w.nu_a = ay.mu_a;
        w.nu_b = ay.mu_b;
        // Inverse of sigma = sigma_a + sigma_b i (in double, then rounded once).
        const double sb = ax.pitch * (g.ns - 1) / g.st.width(), tb = ay.pitch * (g.nt - 1) / g.st.height();
        const double sa = (ax.origin - g.st.x0) * (g.ns - 1) / g.st.width();
        const double ta = (ay.origin - g.st.y0) * (g.nt - 1) / g.st.height();
        w.gx_b = float(1.0 / sb);
        w.gx_a = float(-sa / sb);
        w.gy_b = float(1.0 / tb);
        w.gy_a = float(-ta / tb);
        f.slabs.push_back(w);
    }
    return f;
}

} // namespace lumigraph::detail

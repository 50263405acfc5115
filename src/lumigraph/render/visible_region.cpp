// SPDX-License-Identifier: MIT
// The part of a slab's ST and UV planes a frame can see.
#include "lumigraph/render/visible_region.h"

#include <algorithm>
#include <limits>

namespace lumigraph {
namespace {

/// `r` cut to the bounding box of the rays through the film rectangle of `c` shrunk by `inset` pixels, on the plane
/// z = `z` (slab space); `r` unchanged where a corner ray does not reach the plane (the footprint is unbounded).
Rect clip_to_frustum(Rect r, const Camera& c, double z, double inset) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    double corners[4][2];
    if (!film_corners_on_plane(c, z, inset, corners)) return r;
    Rect box{inf, -inf, inf, -inf};
    for (const auto& p : corners) {
        box.x0 = std::min(box.x0, p[0]);
        box.x1 = std::max(box.x1, p[0]);
        box.y0 = std::min(box.y0, p[1]);
        box.y1 = std::max(box.y1, p[1]);
    }
    r.x0 = std::max(r.x0, box.x0);
    r.x1 = std::min(r.x1, box.x1);
    r.y0 = std::max(r.y0, box.y0);
    r.y1 = std::min(r.y1, box.y1);
    return r;
}

} // namespace

bool film_corners_on_plane(const Camera& c, double z, double inset, double out[4][2]) {
    const double px[4] = {inset, c.width - inset, c.width - inset, inset};
    const double py[4] = {inset, inset, c.height - inset, c.height - inset};
    const Vec3 e = c.eye;
    for (int n = 0; n < 4; ++n) {
        const Vec3 ray = c.ray_direction(px[n], py[n]);
        if (!(ray.z < 0)) return false;
        const double t = (z - e.z) / ray.z;
        out[n][0] = e.x + t * ray.x;
        out[n][1] = e.y + t * ray.y;
    }
    return true;
}

Rect visible_st_region(const SlabGeometry& g, const Camera& c, double inset) {
    const Vec3 e = c.eye;
    const double d = g.st_z;
    // The ST point S of a ray from E meets the UV plane at U = E + k (S - E), k = E.z / (E.z - d) > 1.
    const double k = e.z / (e.z - d);
    Rect r = g.st;
    r.x0 = std::max(r.x0, e.x + (g.uv.x0 - e.x) / k);
    r.x1 = std::min(r.x1, e.x + (g.uv.x1 - e.x) / k);
    r.y0 = std::max(r.y0, e.y + (g.uv.y0 - e.y) / k);
    r.y1 = std::min(r.y1, e.y + (g.uv.y1 - e.y) / k);
    return clip_to_frustum(r, c, d, inset);
}

Rect visible_uv_region(const SlabGeometry& g, const Camera& c, double inset) {
    const Vec3 e = c.eye;
    constexpr double inf = std::numeric_limits<double>::infinity();
    Rect r = g.uv;
    // A line from E through U on the UV plane meets the ST plane at S = E + (U - E) f, f = (E.z - d) / E.z.
    const double f = (e.z - g.st_z) / e.z;
    auto limit = [&](double& lo, double& hi, double st_lo, double st_hi, double eye) {
        if (f == 0) {
            if (eye < st_lo || eye > st_hi) lo = inf, hi = -inf;
            return;
        }
        const double a = eye + (st_lo - eye) / f, b = eye + (st_hi - eye) / f;
        lo = std::max(lo, std::min(a, b));
        hi = std::min(hi, std::max(a, b));
    };
    limit(r.x0, r.x1, g.st.x0, g.st.x1, e.x);
    limit(r.y0, r.y1, g.st.y0, g.st.y1, e.y);
    return clip_to_frustum(r, c, 0.0, inset);
}

} // namespace lumigraph

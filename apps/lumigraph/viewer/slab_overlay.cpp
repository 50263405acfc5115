// SPDX-License-Identifier: MIT
#include "viewer/slab_overlay.h"

#include <optional>

namespace lumigraph::viewer {
namespace {

/// The film position (pixels) where the ray from the eye to `p` meets the film plane, if `p` is in front.
std::optional<std::pair<double, double>> project(const Camera& c, const Vec3& p) {
    const Vec3 normal = cross(c.film_x, c.film_y);
    const Vec3 d = p - c.eye;
    const double towards_film = dot(c.film_origin - c.eye, normal);
    const double along = dot(d, normal);
    if (along * towards_film <= 0) return std::nullopt;
    const Vec3 q = c.eye + (towards_film / along) * d - c.film_origin;
    return std::pair{dot(q, c.film_x) / dot(c.film_x, c.film_x), dot(q, c.film_y) / dot(c.film_y, c.film_y)};
}

void add(std::vector<OverlaySegment>& out, const Camera& c, const Vec3& a, const Vec3& b, int kind) {
    const auto pa = project(c, a), pb = project(c, b);
    if (pa && pb) out.push_back({pa->first, pa->second, pb->first, pb->second, kind});
}

void add_rect(std::vector<OverlaySegment>& out, const Camera& c, const RigidTransform& world, const Rect& r, double z,
              int kind) {
    const Vec3 corners[4] = {{r.x0, r.y0, z}, {r.x1, r.y0, z}, {r.x1, r.y1, z}, {r.x0, r.y1, z}};
    for (int i = 0; i < 4; ++i)
        add(out, c, world.apply_point(corners[i]), world.apply_point(corners[(i + 1) % 4]), kind);
}

} // namespace

std::vector<OverlaySegment> slab_overlay(const LightField& light_field, const Camera& camera) {
    std::vector<OverlaySegment> out;
    for (const Slab& slab : light_field.slabs()) {
        const SlabGeometry& g = slab.geometry();
        const RigidTransform& w = g.world_from_slab;
        for (int i = 1; i + 1 < g.ns; ++i)
            add(out, camera, w.apply_point(g.node_position(i, 0)), w.apply_point(g.node_position(i, g.nt - 1)), 2);
        for (int k = 1; k + 1 < g.nt; ++k)
            add(out, camera, w.apply_point(g.node_position(0, k)), w.apply_point(g.node_position(g.ns - 1, k)), 2);
        add_rect(out, camera, w, g.uv, 0, 1);
        add_rect(out, camera, w, g.st, g.st_z, 0);
    }
    return out;
}

} // namespace lumigraph::viewer

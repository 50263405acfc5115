// SPDX-License-Identifier: MIT
// Deterministic camera paths inside a slab's viewing region.
#include "lumigraph/lightfield/camera_paths.h"

#include "lumigraph/core/error.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lumigraph {

std::optional<PathKind> parse_path_kind(std::string_view name) {
    if (name == "orbit") return PathKind::orbit;
    if (name == "wobble") return PathKind::wobble;
    return std::nullopt;
}

std::vector<Camera> make_camera_path(PathKind kind, const SlabGeometry& g, int frames, int width, int height,
                                     double fov_deg) {
    if (frames < 1 || frames > max_path_frames) fail("camera path: {} frames, expected 1..{}", frames, max_path_frames);
    if (!(fov_deg >= min_fov_deg && fov_deg < 180))
        fail("camera path: field of view {} degrees is outside [{}, 180)", fov_deg, min_fov_deg);
    constexpr double pi = std::numbers::pi;
    const double hu = 0.5 * std::max(g.uv.width(), g.uv.height());
    const double hs = 0.5 * std::min(g.st.width(), g.st.height());
    const Vec3 uv_centre{0.5 * (g.uv.x0 + g.uv.x1), 0.5 * (g.uv.y0 + g.uv.y1), 0};
    const Vec3 st_centre{0.5 * (g.st.x0 + g.st.x1), 0.5 * (g.st.y0 + g.st.y1), g.st_z};
    // Distance that frames the UV square; never nearer than just beyond the ST plane.
    const double z = std::max(hu / std::tan(fov_deg * pi / 360.0), 1.05 * g.st_z);
    const double max_radius = std::max(0.0, (hs - hu * (1 - g.st_z / z)) * z / g.st_z);
    const double radius = 0.8 * max_radius;
    // The eye's offset is measured from the ST centre (the inequality's c_st); it looks at the UV centre.
    std::vector<Camera> path;
    path.reserve(frames);
    for (int f = 0; f < frames; ++f) {
        const double t = double(f) / frames;
        double r = radius, phi = 2 * pi * t;
        Vec3 target = uv_centre;
        if (kind == PathKind::wobble) {
            r = radius * (0.55 + 0.45 * std::sin(2 * pi * 3 * t));
            phi = 2 * pi * t + 0.6 * std::sin(2 * pi * 2 * t);
            target = target + Vec3{0.08 * hu * std::sin(2 * pi * 5 * t), 0.08 * hu * std::cos(2 * pi * 7 * t), 0};
        }
        const Vec3 eye{st_centre.x + r * std::cos(phi), st_centre.y + r * std::sin(phi), z};
        const Camera slab_camera = Camera::look_at(eye, target, {0, 1, 0}, fov_deg, width, height);
        path.push_back(slab_camera.transformed(g.world_from_slab));
        // Absurd geometry (extents near 1e300) overflows here; a path that could not be read back is refused.
        path.back().validate("the slab geometry gives a degenerate camera path: camera");
    }
    return path;
}

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// Naive per-ray reconstruction (the test oracle): no incremental set-up, no SIMD, no threads.
#include "lumigraph/render/cpu/reference_reconstruction.h"

#include "lumigraph/lightfield/aperture_kernel.h"
#include "lumigraph/render/focal_surface.h"
#include "lumigraph/render/slab_rule.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lumigraph {

Color4 bilinear_uv(const Slab& slab, int i, int k, double mu, double nu) {
    const Rgba8* img = slab.node_image(i, k);
    const BilinearTaps taps = bilinear_taps(slab.geometry(), mu, nu);
    Color4 c{};
    for (int t = 0; t < 4; ++t) {
        const Rgba8 p = img[taps.at[t]];
        const double w = taps.weight[t];
        c[0] += w * p.r;
        c[1] += w * p.g;
        c[2] += w * p.b;
        c[3] += w * p.a;
    }
    return c;
}

Color4 shade_plain(const Slab& slab, Basis basis, const SlabHit& hit) {
    NodeWeight w[max_basis_nodes];
    const int n = st_weights(basis, float(hit.sigma), float(hit.tau), slab.geometry().ns, slab.geometry().nt, w);
    Color4 sum{};
    for (int j = 0; j < n; ++j) {
        const Color4 c = bilinear_uv(slab, w[j].i, w[j].k, hit.mu, hit.nu);
        for (int ch = 0; ch < 4; ++ch) sum[ch] += w[j].weight * c[ch];
    }
    return sum;
}

std::optional<Color4> reconstruct_ray(const LightField& lf, Basis basis, const Vec3& eye, const Vec3& ray,
                                      double focal_plane_z, double aperture) {
    SlabHit best_hit{};
    const int best = choose_slab(lf, eye, ray, best_hit);
    if (best < 0) return std::nullopt;
    const Slab& slab = lf.slab(best);
    if (focal_plane_z != 0 || aperture != 0) {
        const SlabGeometry& g = slab.geometry();
        const RigidTransform slab_from_world = g.world_from_slab.inverse();
        const Vec3 focal_point =
            ray_point_at_z(slab_from_world.apply_point(eye), slab_from_world.apply_vector(ray), focal_plane_z);
        std::vector<NodeWeight> w;
        aperture_st_weights(basis, aperture_scale(aperture), best_hit.sigma, best_hit.tau, g.ns, g.nt, w);
        Color4 sum{};
        for (const NodeWeight& n : w) {
            const UvPoint uv = uv_for_node(g.node_position(n.i, n.k), focal_point);
            const Color4 c = bilinear_uv(slab, n.i, n.k, g.mu_of(uv.x), g.nu_of(uv.y));
            for (int ch = 0; ch < 4; ++ch) sum[ch] += double(n.weight) * c[ch];
        }
        return sum;
    }
    return shade_plain(slab, basis, best_hit);
}

Rgba8 rounded_rgba8(const std::optional<Color4>& colour, Rgba8 background) {
    auto to8 = [](double v) { return std::uint8_t(std::clamp(std::floor(v + 0.5), 0.0, 255.0)); };
    return colour ? Rgba8{to8((*colour)[0]), to8((*colour)[1]), to8((*colour)[2]), to8((*colour)[3])} : background;
}

Image reconstruct_reference(const LightField& lf, Basis basis, const Camera& camera, Rgba8 background) {
    Image out(camera.width, camera.height);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
            out.at(x, y) = rounded_rgba8(reconstruct_ray(lf, basis, camera.eye, camera.ray_direction(x + 0.5, y + 0.5),
                                                         camera.focal_plane_z, camera.aperture),
                                         background);
    return out;
}

} // namespace lumigraph

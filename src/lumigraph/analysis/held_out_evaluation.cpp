// SPDX-License-Identifier: MIT
// Held-out view evaluation: even-node sub-grid, film-plane cameras on the ST plane, PSNR/SSIM against real views.
#include "lumigraph/analysis/held_out_evaluation.h"

#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/core/error.h"
#include "lumigraph/parallel/guided_for.h"
#include "lumigraph/render/renderer_registry.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

namespace lumigraph {
namespace {

Image node_as_image(const Slab& slab, int i, int k) {
    const SlabGeometry& g = slab.geometry();
    Image img(g.nu, g.nv);
    std::memcpy(img.data(), slab.node_image(i, k), g.node_pixels() * sizeof(Rgba8));
    return img;
}

} // namespace

LightField even_node_light_field(const LightField& light_field) {
    if (light_field.slab_count() != 1)
        fail("held-out evaluation needs a one-slab light field, got {} slabs", light_field.slab_count());
    const Slab& full = light_field.slab(0);
    const SlabGeometry& g = full.geometry();
    if (g.ns < 3 || g.nt < 3) fail("held-out evaluation needs at least 3x3 cameras, got {}x{}", g.ns, g.nt);
    SlabGeometry kept = g;
    kept.ns = (g.ns + 1) / 2;
    kept.nt = (g.nt + 1) / 2;
    const Vec3 last = g.node_position(2 * (kept.ns - 1), 2 * (kept.nt - 1));
    kept.st.x1 = last.x;
    kept.st.y1 = last.y;
    Slab slab = Slab::allocate(kept);
    for (int k = 0; k < kept.nt; ++k)
        for (int i = 0; i < kept.ns; ++i)
            std::memcpy(slab.mutable_node_image(i, k), full.node_image(2 * i, 2 * k), g.node_pixels() * sizeof(Rgba8));
    std::vector<Slab> slabs;
    slabs.push_back(std::move(slab));
    return LightField(std::move(slabs));
}

Camera st_plane_camera(const SlabGeometry& g, double s, double t) {
    const RigidTransform& world_from_slab = g.world_from_slab;
    Camera c;
    c.eye = world_from_slab.apply_point({s, t, g.st_z});
    c.film_origin = world_from_slab.apply_point({g.uv.x0, g.uv.y0, 0});
    c.film_x = world_from_slab.apply_vector({g.uv.width() / g.nu, 0, 0});
    c.film_y = world_from_slab.apply_vector({0, g.uv.height() / g.nv, 0});
    c.width = g.nu;
    c.height = g.nv;
    return c;
}

HeldOutReport evaluate_held_out(const LightField& light_field, const std::string& method, Basis basis, WorkerPool& pool,
                                const std::function<void(double)>& progress,
                                const std::optional<PlaneSweepOptions>& estimate_depth, int depth_vote_radius) {
    const auto start = std::chrono::steady_clock::now();
    LightField kept = even_node_light_field(light_field);
    double depth_seconds = 0;
    RenderOptions options{basis, {}};
    options.depth_vote_radius = depth_vote_radius;
    if (estimate_depth) {
        kept = with_estimated_depth(kept, *estimate_depth, pool);
        depth_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        options.depth = DepthSource::stored;
    }
    const Slab& full = light_field.slab(0);
    const SlabGeometry& g = full.geometry();
    const SlabGeometry& kg = kept.slab(0).geometry();
    const auto renderer = make_renderer(method, kept, options, pool);

    HeldOutReport r;
    r.method = renderer->method();
    r.basis = basis;
    r.kept_ns = kg.ns;
    r.kept_nt = kg.nt;
    r.depth_seconds = depth_seconds;
    r.estimated_depth = estimate_depth.has_value();
    std::vector<std::pair<int, int>> held_out;
    for (int k = 0; k <= 2 * (kg.nt - 1); ++k)
        for (int i = 0; i <= 2 * (kg.ns - 1); ++i)
            if (i % 2 || k % 2) held_out.emplace_back(i, k);

    // Render every view (each frame parallel inside), then score them in parallel across views
    std::vector<Image> rendered(held_out.size());
    for (std::size_t n = 0; n < held_out.size(); ++n) {
        const auto [i, k] = held_out[n];
        const Vec3 p = g.node_position(i, k);
        renderer->render(st_plane_camera(g, p.x, p.y), rendered[n]);
        if (progress) progress(0.5 * double(n + 1) / double(held_out.size()));
    }
    r.views.resize(held_out.size());
    guided_for(
        pool, held_out.size(),
        [&](std::size_t n, int) {
            HeldOutView& v = r.views[n];
            v.i = held_out[n].first;
            v.k = held_out[n].second;
            const Image truth = node_as_image(full, v.i, v.k);
            v.psnr = psnr(rendered[n], truth);
            v.ssim = ssim(rendered[n], truth);
            // Nearest kept node: odd indices round down (equal distance either way on a regular grid)
            v.baseline_i = v.i - v.i % 2;
            v.baseline_k = v.k - v.k % 2;
            const Image nearest = node_as_image(full, v.baseline_i, v.baseline_k);
            v.baseline_psnr = psnr(nearest, truth);
            v.baseline_ssim = ssim(nearest, truth);
        },
        [&](std::size_t finished) {
            if (progress) progress(0.5 + 0.5 * double(finished) / double(held_out.size()));
        });
    double sum_psnr = 0, sum_ssim = 0, sum_base_psnr = 0, sum_base_ssim = 0;
    r.worst_psnr = r.baseline_worst_psnr = std::numeric_limits<double>::infinity();
    for (const HeldOutView& v : r.views) {
        sum_psnr += v.psnr;
        sum_ssim += v.ssim;
        sum_base_psnr += v.baseline_psnr;
        sum_base_ssim += v.baseline_ssim;
        r.worst_psnr = std::min(r.worst_psnr, v.psnr);
        r.baseline_worst_psnr = std::min(r.baseline_worst_psnr, v.baseline_psnr);
    }
    const double count = double(r.views.size());
    r.mean_psnr = sum_psnr / count;
    r.mean_ssim = sum_ssim / count;
    r.baseline_mean_psnr = sum_base_psnr / count;
    r.baseline_mean_ssim = sum_base_ssim / count;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

} // namespace lumigraph

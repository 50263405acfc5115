// SPDX-License-Identifier: MIT
// Light field synthesis: node images traced in parallel, one guided-queue item per ST node across all slabs.
#include "lumigraph/synth/synthesize.h"

#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/parallel/guided_for.h"

#include <algorithm>
#include <cmath>

namespace lumigraph {

Camera node_camera(const SlabGeometry& geometry, int i, int k) {
    const RigidTransform& world_from_slab = geometry.world_from_slab;
    Camera c;
    c.eye = world_from_slab.apply_point(geometry.node_position(i, k));
    c.film_origin = world_from_slab.apply_point({geometry.uv.x0, geometry.uv.y0, 0});
    c.film_x = world_from_slab.apply_vector({geometry.uv.width() / geometry.nu, 0, 0});
    c.film_y = world_from_slab.apply_vector({0, geometry.uv.height() / geometry.nv, 0});
    c.width = geometry.nu;
    c.height = geometry.nv;
    return c;
}

void synthesize_node_image(const Scene& scene, const SlabGeometry& geometry, int i, int k, Rgba8* samples,
                           float* depth) {
    const Camera camera = node_camera(geometry, i, k);
    const RigidTransform slab_from_world = geometry.world_from_slab.inverse();
    const double below_st = geometry.st_z * (1 - 1e-6); // a grazing hit may round onto the ST plane
    for (int l = 0; l < geometry.nv; ++l)
        for (int j = 0; j < geometry.nu; ++j) {
            const Vec3 ray = camera.ray_direction(j + 0.5, l + 0.5);
            double t = 0;
            const std::size_t at = std::size_t(l) * geometry.nu + j;
            samples[at] = scene.trace(camera.eye, ray, t);
            if (!depth) continue;
            depth[at] =
                std::isfinite(t) ? float(std::min(slab_from_world.apply_point(camera.eye + t * ray).z, below_st)) : NAN;
        }
}

LightField synthesize_light_field(const Scene& scene, const std::vector<SlabGeometry>& geometries, WorkerPool& pool,
                                  const std::function<void(double fraction)>& progress, bool with_depth) {
    if (geometries.empty() || int(geometries.size()) > max_slabs)
        fail("synthesize: {} slab geometries, expected 1..{}", geometries.size(), max_slabs);
    std::vector<Slab> slabs;
    std::vector<std::vector<float>> depths(geometries.size());
    std::vector<std::size_t> first_node; // global index of each slab's node (0, 0)
    std::size_t nodes = 0;
    for (const SlabGeometry& g : geometries) {
        if (with_depth) depths[slabs.size()].resize(g.sample_count());
        slabs.push_back(Slab::allocate(g));
        first_node.push_back(nodes);
        nodes += std::size_t(g.ns) * g.nt;
    }

    const GuidedForResult run = guided_for(
        pool, nodes,
        [&](std::size_t node, int) {
            if (interrupt_requested()) return false; // stop at the next node image
            std::size_t s = 0;
            while (s + 1 < slabs.size() && node >= first_node[s + 1]) ++s;
            const SlabGeometry& g = slabs[s].geometry();
            const std::size_t local = node - first_node[s];
            const int i = int(local % std::size_t(g.ns)), k = int(local / std::size_t(g.ns));
            float* depth = with_depth ? depths[s].data() + (std::size_t(k) * g.ns + i) * g.node_pixels() : nullptr;
            synthesize_node_image(scene, g, i, k, slabs[s].mutable_node_image(i, k), depth);
            return true;
        },
        [&](std::size_t finished) {
            if (progress) progress(double(finished) / double(nodes));
        });
    throw_if_interrupted(
        fmt::format("synthesis stopped after {} of {} node images; nothing written", run.finished, nodes));
    if (progress) progress(1.0);
    if (with_depth)
        for (std::size_t s = 0; s < slabs.size(); ++s)
            slabs[s].set_depth(std::make_shared<const std::vector<float>>(std::move(depths[s])),
                               DepthOrigin::ray_traced, "synthesize");
    return LightField(std::move(slabs));
}

} // namespace lumigraph

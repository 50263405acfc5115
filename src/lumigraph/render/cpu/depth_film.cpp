// SPDX-License-Identifier: MIT
// The depth path's per-pixel part: the slab rule and the depth proxy of every film pixel, in bands of rows.
#include "lumigraph/render/cpu/depth_film.h"

#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/cpu/depth_lanes.h"

#include <atomic>

namespace lumigraph {

DepthFilm depth_film(const LightField& lf, int vote_radius, const Camera& camera, WorkerPool& pool) {
    DepthFilm film;
    film.width = camera.width;
    film.height = camera.height;
    const std::size_t pixels = std::size_t(camera.width) * std::size_t(camera.height);
    film.ray.assign(pixels * 4, 0.0f);
    film.depth.assign(pixels * 4, 0.0f);
    for (std::size_t p = 0; p < pixels; ++p) film.depth[p * 4 + 3] = -1;
    std::vector<Camera> slab_cameras;
    for (const Slab& slab : lf.slabs()) slab_cameras.push_back(slab_camera(slab.geometry(), camera));
    // Bands of 8 rows taken in turn, so that the workers' shares stay even whatever the film shows.
    constexpr int band = 8;
    std::atomic<int> next{0};
    std::atomic<std::int64_t> covered{0}, voted{0};
    pool.run([&](int) {
        BlockHits block;
        std::vector<RayDepth> depths;
        for (int y0 = next.fetch_add(band); y0 < camera.height; y0 = next.fetch_add(band)) {
            block_hits(lf, slab_cameras, 0, camera.width, y0, std::min(y0 + band, camera.height), block);
            for (std::size_t s = 0; s < block.hits.size(); ++s) {
                const std::vector<SlabHit>& hits = block.hits[s];
                depths.resize(hits.size());
                voted +=
                    detail::depths_of_hits(lf.slab(int(s)), vote_radius, hits.data(), int(hits.size()), depths.data());
                covered += std::int64_t(hits.size());
                for (std::size_t n = 0; n < hits.size(); ++n) {
                    float* r = &film.ray[std::size_t(block.pixels[s][n]) * 4];
                    float* d = &film.depth[std::size_t(block.pixels[s][n]) * 4];
                    r[0] = float(hits[n].sigma), r[1] = float(hits[n].tau), r[2] = float(hits[n].mu);
                    r[3] = float(hits[n].nu);
                    d[0] = float(depths[n].z), d[1] = float(depths[n].front_z), d[2] = float(depths[n].front_weight);
                    d[3] = float(s);
                }
            }
        }
    });
    film.covered = covered;
    film.voted = voted;
    return film;
}

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// The depth path's SIMD lanes (render/cpu/depth_lanes.h) against its per-ray code: the same bits for every ray of
// scenes with silhouettes, misses and occlusion, every basis, under every SIMD target; rays with and without a vote.
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/cpu/depth_lanes.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "support/light_fields.h"
#include "support/simd_targets.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

LightField scene_with_depth(const char* name) {
    WorkerPool pool(2);
    return synthesize_light_field(*make_scene(name), {benchmark_slab_geometry(8, 7, 40, 36)}, pool, {}, true);
}

/// The hits of every pixel of `camera` that the slab covers.
std::vector<SlabHit> hits_of(const LightField& lf, const Camera& camera) {
    std::vector<SlabHit> hits;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            SlabHit hit{};
            if (choose_slab(lf, camera.eye, camera.ray_direction(x + 0.5, y + 0.5), hit) == 0) hits.push_back(hit);
        }
    return hits;
}

} // namespace

TEST(DepthLanes, EveryRayHasThePerRayCodesBitsUnderEveryTarget) {
    const LightField fruit = scene_with_depth("fruit"), depth = scene_with_depth("depth");
    // Noisy maps (as estimated ones are), the noise within the same-surface tolerance (0.03 st_z): fixed points that
    // take every step, lanes that finish at different steps.
    const LightField noisy_depth = with_noisy_depth(depth, 0.01f, 11);
    const std::vector<Camera> views = {
        Camera::look_at({0.25, -0.15, 3.2}, {0, 0, 0}, {0, 1, 0}, 32, 40, 40), // fruit's off-axis view
        rolled_view({36, 32}),
        Camera::look_at({0.1, 0.05, 0.8}, {0, 0, -0.3}, {0, 1, 0}, 60, 32, 30), // between the planes
        Camera::look_at({0.1, 0.05, 1.0}, {0, 0, 0}, {0, 1, 0}, 60, 32, 30),    // on the ST plane
    };
    // Every basis with the default vote; bilinear with the narrowest vote (2x2 nodes, unsharpened), an odd and the
    // widest one (wider than the 8x7 grid: nodes past its edges repeat).
    const std::vector<std::pair<int, std::vector<Basis>>> votes = {
        {default_depth_vote_radius, {all_bases.begin(), all_bases.end()}},
        {1, {Basis::bilinear}},
        {5, {Basis::bilinear}},
        {max_depth_vote_radius, {Basis::bilinear}}};
    for_each_simd_target([&](const std::string&) {
        for (const auto& [radius, bases] : votes)
            for (const auto& [name, lf] :
                 {std::pair{"fruit", &fruit}, std::pair{"depth", &depth}, std::pair{"noisy", &noisy_depth}})
                for (Basis b : bases) {
                    std::int64_t rays = 0, voted = 0;
                    for (const Camera& c : views) {
                        const std::vector<SlabHit> hits = hits_of(*lf, c);
                        std::vector<std::uint32_t> got(hits.size());
                        voted += detail::shade_hits_with_depth(lf->slab(0), b, radius, hits.data(), int(hits.size()),
                                                               got.data());
                        rays += std::int64_t(hits.size());
                        int wrong = 0;
                        for (std::size_t n = 0; n < hits.size(); ++n)
                            wrong += got[n] !=
                                     pack_rgba(rounded_rgba8(shade_with_depth(lf->slab(0), b, hits[n], radius), {}));
                        EXPECT_EQ(wrong, 0)
                            << name << " " << basis_name(b) << " vote " << radius << " of " << hits.size();
                    }
                    // Both kinds of ray, in vectors of their own: with the vote (edges, misses beside surfaces) and
                    // without (inside a surface, or where no node knows a depth).
                    EXPECT_GT(voted, 0) << name << " " << basis_name(b);
                    EXPECT_LT(voted, rays) << name << " " << basis_name(b);
                    std::printf("[ VOTES ] %-5s %-8s vote %d: %5.1f %% of %lld rays\n", name, basis_name(b), radius,
                                100.0 * double(voted) / double(rays), static_cast<long long>(rays));
                }
        // The depths alone (gl's per-pixel pass): ray_depth's bits, both kinds of ray again.
        for (const int radius : {default_depth_vote_radius, 3})
            for (const auto& [name, lf] :
                 {std::pair{"fruit", &fruit}, std::pair{"depth", &depth}, std::pair{"noisy", &noisy_depth}}) {
                int voted = 0, divided = 0;
                for (const Camera& c : views) {
                    const std::vector<SlabHit> hits = hits_of(*lf, c);
                    std::vector<RayDepth> got(hits.size());
                    voted += detail::depths_of_hits(lf->slab(0), radius, hits.data(), int(hits.size()), got.data());
                    int wrong = 0;
                    for (std::size_t n = 0; n < hits.size(); ++n) {
                        const RayDepth want = ray_depth(lf->slab(0), hits[n], radius);
                        wrong += std::memcmp(&got[n], &want, sizeof want) != 0;
                        divided += want.front_weight > 0;
                    }
                    EXPECT_EQ(wrong, 0) << name << " vote " << radius << " depths of " << hits.size();
                }
                EXPECT_GT(voted, 0) << name;
                EXPECT_GT(divided, 0) << name;
            }
    });
}

TEST(DepthLanes, AnyCountOfRaysIncludingNoneAndAShortTail) {
    const LightField lf = scene_with_depth("depth");
    const std::vector<SlabHit> hits = hits_of(lf, Camera::look_at({0.2, 0.1, 2.8}, {0, 0, 0}, {0, 1, 0}, 30, 16, 8));
    ASSERT_GT(hits.size(), 20u);
    for (int count : {0, 1, 3, 7, 9, 17}) {
        std::vector<std::uint32_t> got(std::size_t(count) + 1, 0xDEADBEEFu);
        detail::shade_hits_with_depth(lf.slab(0), Basis::bilinear, 3, hits.data(), count, got.data());
        for (int n = 0; n < count; ++n)
            EXPECT_EQ(
                got[std::size_t(n)],
                pack_rgba(rounded_rgba8(shade_with_depth(lf.slab(0), Basis::bilinear, hits[std::size_t(n)], 3), {})))
                << count << " " << n;
        EXPECT_EQ(got[std::size_t(count)], 0xDEADBEEFu) << count; // nothing written past the end
    }
}

// SPDX-License-Identifier: MIT
// Light field synthesis: node images equal ground truth through the UV grid, thread-count independence, slab boxes.
#include "lumigraph/core/error.h"
#include "lumigraph/synth/synthesize.h"
#include "lumigraph/synth/truth.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace lumigraph;

namespace {

SlabGeometry small_geometry() {
    SlabGeometry g = benchmark_slab_geometry(4, 3, 40, 30);
    return g;
}

Image node_image(const Slab& slab, int i, int k) {
    const SlabGeometry& g = slab.geometry();
    Image image(g.nu, g.nv);
    std::memcpy(image.data(), slab.node_image(i, k), g.node_pixels() * sizeof(Rgba8));
    return image;
}

std::size_t covered_samples(const Slab& slab) {
    std::size_t n = 0;
    for (std::size_t s = 0; s < slab.geometry().sample_count(); ++s) n += slab.samples()[s].a == 255;
    return n;
}

} // namespace

TEST(Synthesize, NodeImagesEqualTruthThroughTheUvGrid) {
    auto scene = make_scene("fruit");
    WorkerPool pool(2);
    const SlabGeometry g = small_geometry();
    const LightField lf = synthesize_light_field(*scene, {g}, pool);
    ASSERT_EQ(lf.slab_count(), 1);
    const double du = g.uv.width() / g.nu, dv = g.uv.height() / g.nv;
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            // The film-plane camera at the node whose pixel centres are the UV samples.
            Camera c;
            c.eye = g.node_position(i, k);
            c.film_origin = {g.uv.x0, g.uv.y0, 0};
            c.film_x = {du, 0, 0};
            c.film_y = {0, dv, 0};
            c.width = g.nu;
            c.height = g.nv;
            const Image truth = render_truth(*scene, c, pool);
            EXPECT_EQ(node_image(lf.slab(0), i, k), truth) << "node " << i << "," << k;
        }
    EXPECT_GT(covered_samples(lf.slab(0)), g.sample_count() / 4);
}

TEST(Synthesize, NodeCameraPixelCentresAreTheUvSamples) {
    std::vector<SlabGeometry> geometries = box_slab_geometries(6, 3, 2, 7, 5);
    geometries.push_back(small_geometry());
    for (const SlabGeometry& g : geometries)
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) {
                const Camera c = node_camera(g, i, k);
                EXPECT_EQ(c.width, g.nu);
                EXPECT_EQ(c.height, g.nv);
                const Vec3 eye = g.world_from_slab.apply_point(g.node_position(i, k));
                EXPECT_LT(length(c.eye - eye), 1e-12);
                for (int l = 0; l < g.nv; ++l)
                    for (int j = 0; j < g.nu; ++j) {
                        const Vec3 sample = g.world_from_slab.apply_point(g.sample_position(j, l));
                        EXPECT_LT(length(c.eye + c.ray_direction(j + 0.5, l + 0.5) - sample), 1e-12);
                    }
            }
}

TEST(Synthesize, OneAndTwoThreadsAreBitIdentical) {
    auto scene = make_scene("depth");
    const std::vector<SlabGeometry> geometries = box_slab_geometries(3, 5, 4, 24, 20);
    WorkerPool one(1), two(2);
    const LightField a = synthesize_light_field(*scene, geometries, one);
    const LightField b = synthesize_light_field(*scene, geometries, two);
    ASSERT_EQ(a.slab_count(), 3);
    ASSERT_EQ(b.slab_count(), 3);
    for (int s = 0; s < 3; ++s)
        EXPECT_EQ(std::memcmp(a.slab(s).samples(), b.slab(s).samples(), a.slab(s).geometry().sample_bytes()), 0);
}

TEST(Synthesize, EverySlabOfABoxSeesTheObject) {
    auto scene = make_scene("fruit");
    WorkerPool pool(2);
    for (int count = 2; count <= 6; ++count) {
        const LightField lf = synthesize_light_field(*scene, box_slab_geometries(count, 3, 3, 24, 24), pool);
        ASSERT_EQ(lf.slab_count(), count);
        for (int s = 0; s < count; ++s) {
            const std::size_t covered = covered_samples(lf.slab(s));
            EXPECT_GT(covered, lf.slab(s).geometry().sample_count() / 20) << count << " slabs, slab " << s;
            EXPECT_LT(covered, lf.slab(s).geometry().sample_count()) << count << " slabs, slab " << s;
        }
    }
}

TEST(Synthesize, PlaneNodesAllSeeTheSameUvImage) {
    // The plane lies on the UV plane, so every node sees each UV sample at the same point: a view-independent slab.
    auto scene = make_scene("plane");
    WorkerPool pool(2);
    const LightField lf = synthesize_light_field(*scene, {benchmark_slab_geometry(3, 3, 32, 32)}, pool);
    const Image first = node_image(lf.slab(0), 0, 0);
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) EXPECT_EQ(node_image(lf.slab(0), i, k), first);
    EXPECT_EQ(covered_samples(lf.slab(0)), lf.slab(0).geometry().sample_count());
}

TEST(Synthesize, ProgressRisesToOneAndBadInputThrows) {
    auto scene = make_scene("plane");
    WorkerPool pool(2);
    double last = -1;
    bool monotone = true;
    synthesize_light_field(*scene, {benchmark_slab_geometry(6, 6, 8, 8)}, pool, [&](double f) {
        monotone = monotone && f >= last;
        last = f;
    });
    EXPECT_TRUE(monotone);
    EXPECT_EQ(last, 1.0);
    EXPECT_THROW(synthesize_light_field(*scene, {}, pool), Error);
    EXPECT_THROW(synthesize_light_field(*scene, {benchmark_slab_geometry(1, 4, 8, 8)}, pool), Error);
}

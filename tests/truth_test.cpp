// SPDX-License-Identifier: MIT
// Ground truth: every benchmark pixel sees the plane, thread-count independence, degenerate cameras rejected.
#include "lumigraph/core/error.h"
#include "lumigraph/synth/truth.h"

#include <gtest/gtest.h>

using namespace lumigraph;

TEST(Truth, BenchmarkViewOfThePlaneIsFullyCovered) {
    auto scene = make_scene("plane");
    WorkerPool pool(2);
    const Image image = render_truth(*scene, benchmark_camera(64, 48), pool);
    ASSERT_EQ(image.width(), 64);
    ASSERT_EQ(image.height(), 48);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) ASSERT_EQ(image.at(x, y).a, 255) << x << "," << y;
}

TEST(Truth, PixelsAreTracedThroughPixelCentres) {
    auto scene = make_scene("fruit");
    WorkerPool pool(1);
    const Camera camera = Camera::look_at({0.3, -2.5, 1.5}, {0, 0, -0.2}, {0, 0, 1}, 40, 21, 17);
    const Image image = render_truth(*scene, camera, pool);
    for (int y = 0; y < camera.height; y += 4)
        for (int x = 0; x < camera.width; x += 5)
            EXPECT_EQ(image.at(x, y), scene->trace(camera.eye, camera.ray_direction(x + 0.5, y + 0.5)));
}

TEST(Truth, OneAndTwoThreadsAgreeAndBadCamerasThrow) {
    auto scene = make_scene("depth");
    WorkerPool one(1), two(2);
    const Camera camera = Camera::look_at({1, 1.5, 2}, {0, 0, -0.2}, {0, 0, 1}, 50, 64, 40);
    EXPECT_EQ(render_truth(*scene, camera, one), render_truth(*scene, camera, two));
    Camera bad = camera;
    bad.width = 0;
    EXPECT_THROW(render_truth(*scene, bad, one), Error);
}

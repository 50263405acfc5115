// SPDX-License-Identifier: MIT
// Procedural scenes: intersections against analytic answers, scene extents, the plane oracle's smooth
// texture.
#include "lumigraph/core/error.h"
#include "lumigraph/synth/scene.h"
#include "support/image_compare.h"

#include <gtest/gtest.h>

#include <string>

#include <algorithm>
#include <cmath>
#include <random>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

// World position of the nearest hit along origin + t direction, via the primitives; false on a miss.
bool nearest_hit(const Scene& scene, const Vec3& origin, const Vec3& direction, Vec3& point) {
    double t_max = INFINITY;
    Hit hit;
    bool any = false;
    for (const Primitive& p : scene.primitives())
        if (p.intersect(origin, direction, 0.0, t_max, hit)) {
            t_max = hit.t;
            any = true;
        }
    if (any) point = origin + t_max * direction;
    return any;
}

} // namespace

TEST(Scene, NamesAreValidAndUnknownNamesListThem) {
    for (const std::string& name : scene_names()) {
        auto scene = make_scene(name);
        ASSERT_TRUE(scene);
        EXPECT_FALSE(scene->primitives().empty()) << name;
    }
    try {
        make_scene("teapot");
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("teapot"), std::string::npos);
        for (const std::string& name : scene_names()) EXPECT_NE(what.find(name), std::string::npos) << what;
    }
}

TEST(Primitive, IntersectionsMatchAnalyticAnswers) {
    Scene scene;
    scene.add_sphere({0, 0, -2}, 0.5, {});
    Hit hit;
    ASSERT_TRUE(scene.primitives()[0].intersect({0, 0, 0}, {0, 0, -2}, 0, INFINITY, hit));
    EXPECT_NEAR(hit.t, 0.75, 1e-12); // unnormalised direction: z = -1.5 at t = 0.75
    EXPECT_NEAR(hit.normal.z, 1, 1e-12);
    EXPECT_FALSE(scene.primitives()[0].intersect({0, 0, 0}, {0, 1, 0}, 0, INFINITY, hit));

    scene.add_ellipsoid({1, 0, 0}, {2, 0.5, 0.25}, {0, 1, 0}, {-1, 0, 0}, {}); // long axis along world y
    ASSERT_TRUE(scene.primitives()[1].intersect({1, 5, 0}, {0, -1, 0}, 0, INFINITY, hit));
    EXPECT_NEAR(hit.t, 3, 1e-12);
    EXPECT_NEAR(hit.normal.y, 1, 1e-12);
    ASSERT_TRUE(scene.primitives()[1].intersect({5, 0, 0}, {-1, 0, 0}, 0, INFINITY, hit));
    EXPECT_NEAR(hit.t, 3.5, 1e-12);

    scene.add_box({-1, -1, -1}, {1, 1, 0}, {});
    ASSERT_TRUE(scene.primitives()[2].intersect({0.5, 0.2, 3}, {0, 0, -1}, 0, INFINITY, hit));
    EXPECT_NEAR(hit.t, 3, 1e-12);
    EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
    ASSERT_TRUE(scene.primitives()[2].intersect({-4, 0, -0.5}, {1, 0, 0}, 0, INFINITY, hit));
    EXPECT_NEAR(hit.t, 3, 1e-12);
    EXPECT_FALSE(scene.primitives()[2].intersect({-4, 2, -0.5}, {1, 0, 0}, 0, INFINITY, hit));

    scene.add_rectangle(-1, 1, -2, 2, 0.5, {});
    ASSERT_TRUE(scene.primitives()[3].intersect({0, 1.5, 1.5}, {0, 0, -2}, 0, INFINITY, hit));
    EXPECT_NEAR(hit.t, 0.5, 1e-12);
    EXPECT_FALSE(scene.primitives()[3].intersect({1.5, 0, 1.5}, {0, 0, -1}, 0, INFINITY, hit));
}

TEST(Scene, TraceShadesHitsAndReturnsTransparentBlackOnMisses) {
    auto scene = make_scene("fruit");
    EXPECT_EQ(scene->trace({0, 0, 1}, {0, 1, 0}), Rgba8({0, 0, 0, 0}));
    const Rgba8 c = scene->trace({0, 0, 1}, {0.1, 0.05, -1});
    EXPECT_EQ(c.a, 255);
    EXPECT_GT(int(c.r) + c.g + c.b, 30);
}

TEST(Scene, FruitAndDepthLieInTheirBoxes) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (const char* name : {"fruit", "depth"}) {
        auto scene = make_scene(name);
        double z_min = INFINITY, z_max = -INFINITY;
        for (int n = 0; n < 20000; ++n) {
            // Rays from a sphere of radius 4 towards random points near the object.
            const Vec3 origin = 4 * normalize(Vec3{u(rng), u(rng), u(rng)});
            const Vec3 target{u(rng), u(rng), 0.9 * u(rng) - 0.1};
            Vec3 p;
            if (!nearest_hit(*scene, origin, target - origin, p)) continue;
            EXPECT_LE(std::abs(p.x), 1 + 1e-9) << name;
            EXPECT_LE(std::abs(p.y), 1 + 1e-9) << name;
            z_min = std::min(z_min, p.z);
            z_max = std::max(z_max, p.z);
        }
        EXPECT_GE(z_min, -1 - 1e-9) << name;
        EXPECT_LE(z_max, 0.8 + 1e-9) << name;
        if (std::string(name) == "depth") {
            EXPECT_GT(z_max, 0.7) << name; // depth fills the box: it exists to show ghosting
        } else {
            EXPECT_LE(z_max - z_min, 0.6) << name; // fruit stays near the UV plane: little ghosting at 32x32
        }
    }
}

TEST(Scene, PlaneLiesOnZZeroAndCoversTheUvExtent) {
    auto scene = make_scene("plane");
    for (double x : {-1.5, -0.3, 1.5})
        for (double y : {-1.5, 0.7, 1.5}) {
            Vec3 p;
            ASSERT_TRUE(nearest_hit(*scene, {0.2, -0.4, 1}, Vec3{x, y, 0} - Vec3{0.2, -0.4, 1}, p));
            EXPECT_EQ(p.z, 0.0);
            EXPECT_NEAR(p.x, x, 1e-12);
            EXPECT_NEAR(p.y, y, 1e-12);
        }
}

TEST(Scene, PlaneTextureVariesSmoothlyAndIsViewIndependent) {
    auto scene = make_scene("plane");
    // A 256x256 UV grid over [-1,1]^2 seen from two nodes, as in the benchmark slab.
    constexpr int n = 256;
    const double h = 2.0 / n;
    const auto sample = [&](const Vec3& eye, double u, double v) { return scene->trace(eye, Vec3{u, v, 0} - eye); };
    int lo = 255, hi = 0, max_step = 0, max_midpoint_error = 0;
    for (int l = 0; l < n; ++l)
        for (int j = 0; j < n; ++j) {
            const double u = -1 + (j + 0.5) * h, v = -1 + (l + 0.5) * h;
            const Rgba8 c = sample({-1, -1, 1}, u, v);
            EXPECT_EQ(c, sample({1, 0.5, 1}, u, v));
            lo = std::min(lo, int(c.g));
            hi = std::max(hi, int(c.g));
            if (j + 1 < n) max_step = std::max(max_step, rgb_difference(c, sample({-1, -1, 1}, u + h, v)));
            if (l + 1 < n) max_step = std::max(max_step, rgb_difference(c, sample({-1, -1, 1}, u, v + h)));
            if (j + 1 < n && l + 1 < n) {
                // Bilinear reconstruction at the cell centre against the truth there.
                const Rgba8 c10 = sample({-1, -1, 1}, u + h, v), c01 = sample({-1, -1, 1}, u, v + h),
                            c11 = sample({-1, -1, 1}, u + h, v + h), truth = sample({0, 0, 1}, u + h / 2, v + h / 2);
                const auto mid = [&](auto get) {
                    return int(std::lround((get(c) + get(c10) + get(c01) + get(c11)) / 4.0));
                };
                const int er = std::abs(mid([](Rgba8 p) { return double(p.r); }) - truth.r);
                const int eg = std::abs(mid([](Rgba8 p) { return double(p.g); }) - truth.g);
                const int eb = std::abs(mid([](Rgba8 p) { return double(p.b); }) - truth.b);
                max_midpoint_error = std::max({max_midpoint_error, er, eg, eb});
            }
        }
    EXPECT_GT(hi - lo, 40) << "texture must not be constant";
    EXPECT_LE(max_step, 3) << "neighbouring UV samples must differ by little";
    EXPECT_LE(max_midpoint_error, 1) << "bilinear reconstruction must reach the truth to within 1/255";
}

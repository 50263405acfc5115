// SPDX-License-Identifier: MIT
// Camera paths: deterministic, and every ray from each eye through the UV square meets the ST square.
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/lightfield/camera_paths.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/slab_rule.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace lumigraph;

namespace {

void expect_inside_viewing_region(const std::vector<Camera>& path, const SlabGeometry& g) {
    const RigidTransform slab_from_world = g.world_from_slab.inverse();
    for (const Camera& c : path) {
        const Vec3 eye = slab_from_world.apply_point(c.eye);
        // Rays to points just inside the UV square's edges all hit the node grid.
        for (double a = 0.01; a < 1; a += 0.049)
            for (double b = 0.01; b < 1; b += 0.049) {
                const Vec3 uv{g.uv.x0 + a * g.uv.width(), g.uv.y0 + b * g.uv.height(), 0};
                SlabHit hit;
                ASSERT_TRUE(intersect_slab(g, eye, uv - eye, hit)) << "eye " << eye.x << "," << eye.y << "," << eye.z;
            }
    }
}

} // namespace

TEST(CameraPaths, OrbitAndWobbleStayInsideTheBenchmarkSlabsViewingRegion) {
    const SlabGeometry g = benchmark_slab_geometry(32, 32, 256, 256);
    for (PathKind k : {PathKind::orbit, PathKind::wobble}) {
        const auto path = make_camera_path(k, g, 64, 128, 96, 36);
        ASSERT_EQ(path.size(), 64u);
        EXPECT_EQ(path[3].width, 128);
        expect_inside_viewing_region(path, g);
        // Deterministic, and the eye moves.
        const auto again = make_camera_path(k, g, 64, 128, 96, 36);
        EXPECT_EQ(path[17].eye, again[17].eye);
        EXPECT_GT(length(path[0].eye - path[16].eye), 0.1);
    }
}

TEST(CameraPaths, FollowSlabZeroOfABox) {
    const auto slabs = box_slab_geometries(3, 8, 8, 16, 16);
    for (PathKind k : {PathKind::orbit, PathKind::wobble})
        expect_inside_viewing_region(make_camera_path(k, slabs[0], 40, 64, 64, 40), slabs[0]);
}

TEST(CameraPaths, AbsurdParametersAreRefused) {
    const SlabGeometry g = benchmark_slab_geometry(4, 4, 4, 4);
    EXPECT_ANY_THROW(make_camera_path(PathKind::orbit, g, 0, 64, 64, 36));
    EXPECT_ANY_THROW(make_camera_path(PathKind::orbit, g, 10, 64, 64, 180));
    EXPECT_FALSE(parse_path_kind("spiral").has_value());
}

// Geometry near 1e300: a path is refused, or every camera in it reads back (none with inf, written as null).
TEST(CameraPaths, AbsurdGeometryIsRefusedOrReadsBack) {
    for (double big : {1e100, 1e150, 1e160, 1e200, 1e300})
        for (int which = 0; which < 3; ++which) {
            SlabGeometry g = benchmark_slab_geometry(4, 4, 4, 4);
            if (which == 0) g.st = {-big, big, -big, big};
            if (which == 1) {
                g.uv = {-big, big, -big, big};
                g.st_z = big;
            }
            if (which == 2)
                g.world_from_slab = RigidTransform::from_axes({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {big, -big, big});
            std::vector<Camera> path;
            try {
                path = make_camera_path(PathKind::orbit, g, 4, 64, 64, 36);
            } catch (const Error&) {
                continue;
            }
            for (const Camera& c : path)
                EXPECT_NO_THROW(camera_from_json(nlohmann::json::parse(camera_to_json(c).dump()), "path"))
                    << big << " " << which;
        }
    EXPECT_THROW(make_camera_path(PathKind::orbit, benchmark_slab_geometry(4, 4, 4, 4), 4, 64, 64, 1e-300), Error);
}

// SPDX-License-Identifier: MIT
// Unrectified (parallel-axis) grids: a ray-traced camera array imported with "rectified": false is the light field
// synthesize_light_field makes for the same slab, a new view of it matches the ray-traced truth on the reference
// plane, the same folder imported as rectified does not, and the automatic focus distance finds the plane.
#include "lumigraph/io/import/focus_distance_estimate.h"
#include "lumigraph/io/import/light_field_import.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "lumigraph/synth/truth.h"
#include "support/image_compare.h"
#include "support/temp_folder.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

using namespace lumigraph;
namespace fs = std::filesystem;

namespace {

constexpr int grid_n = 5, side = 64;
constexpr double plane_distance = 2;     // cameras at z = 2, textured plane at z = 0
constexpr double tan_half_fov = 0.5;     // each image sees 2 x 2 units of the plane
constexpr double pitch = 2.0 / side;     // one pixel's footprint on the plane
constexpr double step_s = 1.37 * pitch;  // the plane moves 1.37 px between neighbours along s
constexpr double step_t = 1.152 * pitch; // and 1.152 px along t
const double fov_deg = 2 * std::atan(tan_half_fov) * 180 / 3.14159265358979323846;

// A smoothly textured plane on z = 0 (periods of ~19 px) with a sphere in front of it.
Scene test_scene() {
    Scene scene;
    Texture ground;
    ground.colour_a = {0.5, 0.5, 0.5};
    ground.colour_b = {0.6, 0.5, 0.4}; // albedo within 0.1..0.9: no clipped kinks
    ground.frequency = {1.667, 1.3, 0};
    ground.phase = {0.3, 1.1, 3.14159265358979323846 / 2};
    scene.add_rectangle(-4, 4, -4, 4, 0, ground);
    Texture ball;
    ball.colour_a = {0.6, 0.4, 0.3};
    ball.colour_b = {0.3, 0.3, 0.3};
    ball.frequency = {3, 3, 3};
    scene.add_sphere({0.25, -0.15, 0.6}, 0.25, ball);
    return scene;
}

// Camera (i, k) of the array (i along s = the images' +x, k along t = +y), centred on the grid: at (s, t, D),
// looking down -z, its image centred on its own axis (no lens shift).
Camera array_camera(int i, int k) {
    const double s = (i - (grid_n - 1) / 2.0) * step_s, t = (k - (grid_n - 1) / 2.0) * step_t;
    Camera c;
    c.eye = {s, t, plane_distance};
    c.film_origin = {s - side * pitch / 2, t - side * pitch / 2, 0};
    c.film_x = {pitch, 0, 0};
    c.film_y = {0, pitch, 0};
    c.width = c.height = side;
    return c;
}

// The array as a grid folder: row-major from the top-left camera, plus grid.json with `keys` added.
void write_array(const fs::path& dir, const Scene& scene, const std::string& keys) {
    WorkerPool pool(2);
    fs::create_directories(dir);
    for (int row = 0; row < grid_n; ++row)
        for (int col = 0; col < grid_n; ++col)
            write_png((dir / fmt::format("cam_{}{}.png", row, col)).string(),
                      render_truth(scene, array_camera(col, grid_n - 1 - row), pool));
    std::ofstream(dir / "grid.json") << fmt::format(
        R"({{"columns": {}, "rows": {}, "spacing": [{:.17g}, {:.17g}], "fov_deg": {:.17g}, "order": "row_major",
            "first": "top_left", {}}})",
        grid_n, grid_n, step_s, step_t, fov_deg, keys);
}

// Samples of an imported slab against the slab synthesize_light_field traces for the same geometry: the largest
// RGB difference away from depth edges (where bilinear resampling of an image must differ from one ray per
// sample), the edge samples of every node image included, and the fraction of those more than 2 levels off.
struct SlabAgreement {
    int worst = 0;
    double fraction_over_2 = 0;
    std::size_t compared = 0;
};
SlabAgreement compare_with_synthesis(const Slab& imported, const Scene& scene) {
    const SlabGeometry& g = imported.geometry();
    WorkerPool pool(2);
    const LightField direct = synthesize_light_field(scene, {g}, pool, {}, true);
    const Slab& truth = direct.slab(0);
    SlabAgreement a;
    std::size_t over = 0;
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            const Rgba8* got = imported.node_image(i, k);
            const Rgba8* want = truth.node_image(i, k);
            const float* depth = truth.node_depth(i, k);
            const auto depth_at = [&](int j, int l) {
                return depth[std::size_t(std::clamp(l, 0, g.nv - 1)) * g.nu + std::clamp(j, 0, g.nu - 1)];
            };
            for (int l = 0; l < g.nv; ++l)
                for (int j = 0; j < g.nu; ++j) {
                    const std::size_t at = std::size_t(l) * g.nu + j;
                    bool smooth = true;
                    for (int dl = -1; dl <= 1; ++dl)
                        for (int dj = -1; dj <= 1; ++dj)
                            smooth = smooth && std::abs(depth_at(j + dj, l + dl) - depth[at]) < 0.02f;
                    if (!smooth) continue;
                    const int d = test::rgb_difference(got[at], want[at]);
                    a.worst = std::max(a.worst, d);
                    over += d > 2;
                    ++a.compared;
                }
        }
    a.fraction_over_2 = a.compared ? double(over) / double(a.compared) : 1;
    return a;
}

// A new view between the planes, rendered by rt, against the ray-traced truth on the pixels that see the textured
// plane inside the UV rectangle (one sample in from its edge), unoccluded by the sphere from every camera within 2
// samples around (the samples the reconstruction blends): the largest RGB difference there and how many pixels.
struct ViewAgreement {
    int worst = 0;
    int pixels = 0;
};
ViewAgreement compare_new_view(const LightField& lf, const Scene& scene) {
    const Camera camera = Camera::look_at({0.021, -0.013, 2.15}, {0, 0, 0}, {0, 1, 0}, 20, side, side);
    WorkerPool pool(2);
    const Image truth = render_truth(scene, camera, pool);
    Image rendered;
    make_renderer("rt", lf, RenderOptions{}, pool)->render(camera, rendered);
    const SlabGeometry& g = lf.slab(0).geometry();
    const double du = g.uv.width() / g.nu, dv = g.uv.height() / g.nv;
    ViewAgreement a;
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const Vec3 ray = camera.ray_direction(x + 0.5, y + 0.5);
            const Vec3 on_plane = camera.eye + (-camera.eye.z / ray.z) * ray;
            if (on_plane.x < g.uv.x0 + du || on_plane.x > g.uv.x1 - du || on_plane.y < g.uv.y0 + dv ||
                on_plane.y > g.uv.y1 - dv)
                continue;
            // Seen from every node within 2 samples around (the UV support, widened by the import's resampling)
            bool seen_by_all = true;
            for (int k = 0; k < grid_n && seen_by_all; ++k)
                for (int i = 0; i < grid_n && seen_by_all; ++i)
                    for (int dy = -2; dy <= 2 && seen_by_all; ++dy)
                        for (int dx = -2; dx <= 2 && seen_by_all; ++dx) {
                            const Vec3 eye = g.node_position(i, k);
                            double t = 0;
                            scene.trace(eye, on_plane + Vec3{dx * du, dy * dv, 0} - eye, t);
                            seen_by_all = std::abs(t - 1) < 1e-6;
                        }
            double t = 0;
            scene.trace(camera.eye, ray, t);
            if (!seen_by_all || std::abs(camera.eye.z + t * ray.z) > 1e-6) continue;
            a.worst = std::max(a.worst, test::rgb_difference(rendered.at(x, y), truth.at(x, y)));
            ++a.pixels;
        }
    return a;
}

} // namespace

TEST(ParallelAxisViews, UnrectifiedImportRoundTripOnASyntheticParallelAxisGrid) {
    const Scene scene = test_scene();
    test::TempFolder folder;
    write_array(folder / "array", scene, fmt::format(R"("rectified": false, "focus_distance": {})", plane_distance));
    WorkerPool pool(2);
    const auto imported = import_light_field((folder / "array").string(), {}, pool);
    const SlabGeometry& g = imported.light_field.slab(0).geometry();
    // The common view: the grid spans 4 x 1.37 and 4 x 1.152 px of the 64 px images
    EXPECT_DOUBLE_EQ(g.st_z, plane_distance);
    EXPECT_EQ(g.nu, 58);
    EXPECT_EQ(g.nv, 59);
    EXPECT_NEAR(g.uv.width(), 58 * pitch, 1e-12);
    EXPECT_NEAR(g.uv.x0 + g.uv.x1, 0, 1e-12);
    EXPECT_NEAR(g.st.x1, 2 * step_s, 1e-12);
    EXPECT_FALSE(imported.grid.parallel_axes->focus_estimated);

    const SlabAgreement slab = compare_with_synthesis(imported.light_field.slab(0), scene);
    EXPECT_GT(slab.compared, std::size_t(25 * 50 * 50));
    EXPECT_LE(slab.worst, 2);
    EXPECT_EQ(slab.fraction_over_2, 0);

    const ViewAgreement view = compare_new_view(imported.light_field, scene);
    EXPECT_GT(view.pixels, 1000);
    EXPECT_LE(view.worst, 3);

    // The same views taken as rectified (the old behaviour): every node image is its own camera's footprint, off
    // the common one by up to 2.7 px, and every new view doubles
    write_array(folder / "as_rectified", scene, fmt::format(R"("focal_plane_distance": {})", plane_distance));
    const auto wrong = import_light_field((folder / "as_rectified").string(), {}, pool);
    const SlabAgreement wrong_slab = compare_with_synthesis(wrong.light_field.slab(0), scene);
    EXPECT_GT(wrong_slab.fraction_over_2, 0.5);
    EXPECT_GT(wrong_slab.worst, 20);
    const ViewAgreement wrong_view = compare_new_view(wrong.light_field, scene);
    EXPECT_GT(wrong_view.worst, 10);
}

TEST(ParallelAxisViews, AutomaticFocusDistanceFindsThePlane) {
    const Scene scene = test_scene();
    test::TempFolder folder;
    write_array(folder / "array", scene, R"("rectified": false)");
    WorkerPool pool(2);
    const auto imported = import_light_field((folder / "array").string(), {}, pool);
    const SlabGeometry& g = imported.light_field.slab(0).geometry();
    EXPECT_TRUE(imported.grid.parallel_axes->focus_estimated);
    EXPECT_EQ(imported.grid.parallel_axes->focus_distance, g.st_z);
    EXPECT_NEAR(g.st_z, plane_distance, 0.01 * plane_distance);
    // Whatever D is, the import is the light field of its own slab
    const SlabAgreement slab = compare_with_synthesis(imported.light_field.slab(0), scene);
    EXPECT_LE(slab.worst, 2);
}

TEST(ParallelAxisViews, NeighbourShiftFindsASubPixelTranslation) {
    // b is a shifted by -2.6 px along x (as the next camera along +s sees it), then by -1.3 px along y
    Image a(48, 40), b(48, 40);
    const auto texture = [](double x, double y) {
        return std::uint8_t(128 + 60 * std::cos(0.41 * x + 0.2) + 50 * std::sin(0.29 * y + 0.05 * x));
    };
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 48; ++x) {
            const std::uint8_t va = texture(x, y), vb = texture(x + 2.6, y);
            a.at(x, y) = {va, va, va, 255};
            b.at(x, y) = {vb, vb, vb, 255};
        }
    EXPECT_NEAR(neighbour_shift(a, b, false, 10), 2.6, 0.03);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 48; ++x) {
            const std::uint8_t vb = texture(x, y + 1.3);
            b.at(x, y) = {vb, vb, vb, 255};
        }
    EXPECT_NEAR(neighbour_shift(a, b, true, 10), 1.3, 0.03);
}

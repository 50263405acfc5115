// SPDX-License-Identifier: MIT
// The viewer's rules without a window: the camera controls, the default view, the reduced-resolution rule, the
// last second's figures, the frame's rectangle and the slab overlay.
#include "lumigraph/lightfield/light_field.h"
#include "viewer/frame_display.h"
#include "viewer/frame_history.h"
#include "viewer/motion_resolution.h"
#include "viewer/slab_overlay.h"
#include "viewer/view_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace lumigraph;
using namespace lumigraph::viewer;

namespace {

LightField benchmark_light_field() {
    std::vector<Slab> slabs;
    slabs.push_back(Slab::allocate(benchmark_slab_geometry(4, 4, 2, 2)));
    return LightField(std::move(slabs));
}

void expect_near(const Vec3& a, const Vec3& b, double tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

} // namespace

TEST(ViewCamera, DefaultViewOfTheBenchmarkSlabIsThePapersBenchmarkView) {
    const Camera c = ViewCamera::default_for(benchmark_light_field(), 36).camera(512, 512);
    const Camera b = benchmark_camera(512, 512);
    expect_near(c.eye, b.eye, 1e-12);
    expect_near(c.film_origin, b.film_origin, 1e-12);
    expect_near(c.film_x, b.film_x, 1e-15);
    expect_near(c.film_y, b.film_y, 1e-15);
}

TEST(ViewCamera, OrbitTurnsTheEyeAroundTheLookAtPoint) {
    ViewCamera v = ViewCamera::default_for(benchmark_light_field(), 36);
    const ViewCamera start = v;
    v.orbit(100, 0, 400);
    EXPECT_EQ(v.look_at, start.look_at);
    EXPECT_NEAR(v.distance(), start.distance(), 1e-12);
    EXPECT_GT(length(v.eye - start.eye), 0.1);
    v.orbit(-100, 0, 400);
    expect_near(v.eye, start.eye, 1e-12);
    // Half a turn per window height.
    v.orbit(400, 0, 400);
    expect_near(v.eye, Vec3{0, 0, -start.eye.z}, 1e-9);
    // The pitch stops one degree short of the up axis.
    v = start;
    v.orbit(0, 10000, 400);
    const double elevation = std::asin(dot(normalize(v.eye - v.look_at), Vec3{0, 1, 0}));
    EXPECT_NEAR(elevation, std::numbers::pi / 2 - std::numbers::pi / 180, 1e-9);
}

TEST(ViewCamera, PanMovesTheLookAtPlaneWithTheCursor) {
    ViewCamera v = ViewCamera::default_for(benchmark_light_field(), 36);
    const ViewCamera start = v;
    const Camera c = v.camera(300, 200);
    v.pan(10, 0, 200);
    // Dragging right by 10 pixels moves the view 10 film pixels left, so the scene follows the cursor.
    expect_near(v.look_at - start.look_at, -10.0 * c.film_x, 1e-12);
    expect_near(v.eye - start.eye, -10.0 * c.film_x, 1e-12);
    v = start;
    v.pan(0, 10, 200);
    expect_near(v.look_at - start.look_at, 10.0 * c.film_y, 1e-12);
}

TEST(ViewCamera, DollyAndFly) {
    ViewCamera v = ViewCamera::default_for(benchmark_light_field(), 36);
    const ViewCamera start = v;
    v.dolly(2);
    EXPECT_NEAR(v.distance(), start.distance() * 0.81, 1e-12);
    EXPECT_EQ(v.look_at, start.look_at);
    v.dolly(-2);
    expect_near(v.eye, start.eye, 1e-12);
    v.fly(1, 0, 0, 1.0);
    expect_near(v.eye, start.eye - Vec3{0, 0, 0.5 * start.distance()}, 1e-12);
    expect_near(v.look_at, start.look_at - Vec3{0, 0, 0.5 * start.distance()}, 1e-12);
    v = start;
    v.fly(0, 1, -1, 0.5);
    expect_near(v.eye, start.eye + 0.25 * start.distance() * Vec3{1, -1, 0}, 1e-12);
}

TEST(ViewCamera, LensStepsAndTheSlider) {
    EXPECT_DOUBLE_EQ(lens_focal_step(0, 2, -1), -0.1);
    EXPECT_EQ(lens_focal_step(lens_focal_step(0, 2, -1), 2, 1), 0.0); // back on the UV plane exactly
    EXPECT_DOUBLE_EQ(lens_focal_step(1.79, 2, 1), 1.8);               // stops short of the ST plane
    EXPECT_DOUBLE_EQ(lens_focal_step(-4, 2, -1), -4);
    EXPECT_EQ(lens_aperture_step(0, 1), 1.0);
    EXPECT_EQ(lens_aperture_step(1, 1), 1.5);
    EXPECT_EQ(lens_aperture_step(8, 1), 8.0);
    EXPECT_EQ(lens_aperture_step(1, -1), 0.0);
    EXPECT_EQ(lens_aperture_step(2, -1), 1.5);
    EXPECT_EQ(lens_aperture_of_slider(0.3), 0.0);
    EXPECT_EQ(lens_aperture_of_slider(0.7), 1.0);
    EXPECT_EQ(lens_aperture_of_slider(2.25), 2.25);
    ViewCamera v;
    v.eye = {0, 0, 3};
    v.focal_plane_z = -0.2;
    v.aperture = 2;
    const Camera c = v.camera(8, 8);
    EXPECT_EQ(c.focal_plane_z, -0.2);
    EXPECT_EQ(c.aperture, 2.0);
    Camera d = c;
    d.aperture = 0;
    EXPECT_FALSE(same_camera(c, d));
}

TEST(MotionResolution, SmallestDivisorWithinTheBudgetWhileMovingFullSizeWhenStill) {
    MotionResolution m;
    EXPECT_EQ(m.divisor("rt/bilinear", true), 2); // nothing measured yet
    EXPECT_EQ(m.divisor("rt/bilinear", false), 1);
    m.observe("rt/bilinear", 1, 400); // full size 400 ms: 1/2 = 100 ms, 1/4 = 25 ms
    EXPECT_EQ(m.divisor("rt/bilinear", true), 4);
    EXPECT_EQ(m.divisor("rt/bilinear", false), 1);
    m.observe("rt/bilinear", 4, 2); // 1/4 took 2 ms: full size 32 ms fits the budget
    EXPECT_EQ(m.divisor("rt/bilinear", true), 1);
    m.observe("rt/cubic", 1, 1e6);
    EXPECT_EQ(m.divisor("rt/cubic", true), 8);
    EXPECT_EQ(m.divisor("rt/bilinear", true), 1);
}

TEST(FrameHistory, MedianWorstAndRatesOverTheLastSecond) {
    FrameHistory h;
    const Clock::time_point t0 = Clock::now();
    const auto at = [&](double s) {
        return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
    };
    h.rendered(at(0.0), 500); // more than a second before the last
    for (int i = 0; i < 5; ++i) h.rendered(at(1.0 + 0.1 * i), 10.0 + i);
    for (int i = 0; i < 3; ++i) h.shown(at(1.2 + 0.1 * i));
    for (int i = 0; i < 60; ++i) h.redrawn(at(0.5 + i / 60.0));
    const FrameRates r = h.rates(at(1.5));
    EXPECT_EQ(r.median_ms, 12);
    EXPECT_EQ(r.worst_ms, 14);
    EXPECT_EQ(r.rendered_per_s, 5);
    EXPECT_EQ(r.shown_per_s, 3);
    EXPECT_EQ(r.redraws_per_s, 60);
}

TEST(FrameDisplay, FitRectKeepsTheAspectCentred) {
    const ScreenRect wide = fit_rect(800, 400, 1.0);
    EXPECT_EQ(wide.x, 200);
    EXPECT_EQ(wide.y, 0);
    EXPECT_EQ(wide.width, 400);
    EXPECT_EQ(wide.height, 400);
    const ScreenRect tall = fit_rect(400, 800, 2.0);
    EXPECT_EQ(tall.x, 0);
    EXPECT_EQ(tall.y, 300);
    EXPECT_EQ(tall.width, 400);
    EXPECT_EQ(tall.height, 200);
}

TEST(SlabOverlay, TheBenchmarkViewsFilmIsTheUvSquare) {
    const LightField lf = benchmark_light_field();
    const std::vector<OverlaySegment> segments = slab_overlay(lf, benchmark_camera(512, 512));
    int uv = 0, st = 0, grid = 0;
    for (const OverlaySegment& s : segments) {
        if (s.kind == 1) {
            ++uv;
            for (double c : {s.x0, s.y0, s.x1, s.y1}) EXPECT_TRUE(std::abs(c) < 1e-9 || std::abs(c - 512) < 1e-9) << c;
        }
        st += s.kind == 0;
        grid += s.kind == 2;
    }
    EXPECT_EQ(uv, 4);
    EXPECT_EQ(st, 4);
    EXPECT_EQ(grid, 4); // the 2 inner node lines of 4x4 nodes, each way
}

// SPDX-License-Identifier: MIT
// The camera's lens (focal plane and aperture) in every method: the defaults give today's bits, every aperture is a
// partition of unity, a textured plane off the UV plane reconstructs its ray-traced truth when the focal plane lies
// on it, and rt, sw, gl and the reference reconstruction agree through the lens.
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/lightfield/aperture_kernel.h"
#include "lumigraph/render/cpu/reference_reconstruction.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/focal_surface.h"
#ifdef LUMIGRAPH_WITH_GL
#include "lumigraph/render/gl/egl_context.h"
#endif
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "lumigraph/synth/truth.h"
#include "support/cli_run.h"
#include "support/gl.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/temp_folder.h"
#include "support/views.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

/// FNV-1a over the RGBA bytes of every pixel, row by row.
std::uint64_t pixel_hash(const Image& image) {
    std::uint64_t h = 1469598103934665603ull;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const Rgba8 p = image.at(x, y);
            for (const std::uint8_t b : {p.r, p.g, p.b, p.a}) h = (h ^ b) * 1099511628211ull;
        }
    return h;
}

Image render(const LightField& lf, const std::string& method, Basis basis, const Camera& c,
             const MethodOptions& options = {}) {
    WorkerPool pool(2);
    RenderOptions o;
    o.basis = basis;
    o.method = options;
    Image out;
    make_renderer(method, lf, o, pool)->render(c, out);
    return out;
}

Camera with_lens(Camera c, double focal_plane_z, double aperture) {
    c.focal_plane_z = focal_plane_z;
    c.aperture = aperture;
    return c;
}

std::vector<std::string> methods() {
    std::vector<std::string> names;
    for (const MethodSpec& m : renderer_methods()) names.push_back(m.name);
    return names;
}

} // namespace

// The lens's defaults take the plain path of every method: the bits of the code before the lens existed. The hashes
// are of main's `lumigraph render` (commit 9feb0e9, before the lens) on this fruit file and view; they hold on the
// SIMD target and GL driver they were made with (AVX3, Mesa llvmpipe); elsewhere the test, or its gl part, skips.
TEST(Lens, DefaultsGiveTodaysBitsInEveryMethodAndBasis) {
    LUMIGRAPH_REQUIRE_CLI();
    if (std::string(detail::rt_simd_target()) != "AVX3")
        GTEST_SKIP() << "the recorded hashes are of the AVX3 target; this host runs " << detail::rt_simd_target();
    const TempFolder dir;
    const CliResult r = run_cli("synth --scene fruit --st 8x8 --uv 32x32 -o '" + dir.file("fruit.h5") + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const LightField lf = read_light_field(dir.file("fruit.h5"));
    const Camera c = Camera::look_at({0.3, -0.2, 2.6}, {0, 0, 0}, {0, 1, 0}, 36, 64, 48);
    const std::map<std::string, std::uint64_t> today = {
        {"rt_constant", 0x9e78353d6863cd6dull}, {"rt_linear", 0x5f24497b19847788ull},
        {"rt_bilinear", 0xab6a846b0d713927ull}, {"rt_cubic", 0xed78325285603ec2ull},
        {"sw_constant", 0xf268c23dd21a461eull}, {"sw_linear", 0xc8e4247fb80f7f5eull},
        {"sw_bilinear", 0xa3c1c78dc97bd423ull}, {"sw_cubic", 0xc5e0d7d9cb80263dull},
        {"gl_constant", 0x6c5665ea05fd7128ull}, {"gl_linear", 0x908625285d8a97ceull},
        {"gl_bilinear", 0xed157c96325f7cc4ull}, {"gl_cubic", 0xe24b7e4822fa2c44ull},
    };
    std::string gl_reason;
    bool gl = gl_usable(&gl_reason);
#ifdef LUMIGRAPH_WITH_GL
    if (gl && query_gl_info().renderer.find("llvmpipe") == std::string::npos) {
        gl = false;
        gl_reason = "the recorded gl hashes are of Mesa llvmpipe; this GL is " + query_gl_info().renderer;
    }
#endif
    // A camera file's explicit zeros ("focal_plane_z": 0, "aperture": 0) give a camera without a lens: the same value
    // as `c`, so the renders below stand for it too.
    const Camera zeros = camera_from_json(nlohmann::json::parse(R"({"eye": [0.3, -0.2, 2.6], "look_at": [0, 0, 0],
        "up": [0, 1, 0], "fov_deg": 36, "width": 64, "height": 48, "focal_plane_z": 0, "aperture": 0})"),
                                          "zeros");
    ASSERT_FALSE(zeros.has_lens());
    ASSERT_EQ(camera_to_json(zeros), camera_to_json(c));
    for (const std::string& m : methods()) {
        if (m == "gl" && !gl) {
            std::printf("[ SKIP ] gl: %s\n", gl_reason.c_str());
            continue;
        }
        for (Basis b : all_bases) {
            const std::string name = m + "_" + basis_name(b);
            ASSERT_TRUE(today.count(name)) << name;
            EXPECT_EQ(pixel_hash(render(lf, m, b, c)), today.at(name))
                << name << std::hex << ": recorded 0x" << today.at(name);
        }
    }
}

TEST(Lens, ApertureKernelIsAPartitionOfUnityEverywhere) {
    std::vector<NodeWeight> w;
    for (Basis b : all_bases)
        for (double scale : {1.0, 1.5, 2.0, 3.7, 8.0})
            for (double sigma : {0.0, 0.25, 0.5, 1.0, 2.6, 4.5, 6.99, 7.0})
                for (double tau : {0.0, 0.4, 3.5, 7.0}) {
                    aperture_st_weights(b, scale, sigma, tau, 8, 8, w);
                    double sum = 0;
                    for (const NodeWeight& n : w) {
                        EXPECT_GE(n.weight, 0.0f);
                        EXPECT_TRUE(n.i >= 0 && n.i < 8 && n.k >= 0 && n.k < 8);
                        sum += n.weight;
                    }
                    EXPECT_NEAR(sum, 1.0, 1e-6) << basis_name(b) << " A " << scale << " at " << sigma << "," << tau;
                }
    // Scale 1 is the basis itself.
    NodeWeight plain[max_basis_nodes];
    for (Basis b : all_bases)
        for (double sigma : {0.0, 0.3, 0.5, 2.75, 7.0}) {
            const int n = st_weights(b, float(sigma), 1.6f, 8, 8, plain);
            aperture_st_weights(b, 1.0, sigma, 1.6, 8, 8, w);
            std::map<std::pair<int, int>, double> a, p;
            for (const NodeWeight& x : w) a[{x.i, x.k}] += x.weight;
            for (int j = 0; j < n; ++j) p[{plain[j].i, plain[j].k}] += plain[j].weight;
            for (const auto& [node, weight] : p) EXPECT_NEAR(a[node], weight, 1e-6) << basis_name(b) << " " << sigma;
            for (const auto& [node, weight] : a) EXPECT_NEAR(p[node], weight, 1e-6) << basis_name(b) << " " << sigma;
        }
}

// A light field of one colour renders that colour exactly through any lens, in every method and the reference.
TEST(Lens, ConstantLightFieldRendersConstantForEveryAperture) {
    const SlabGeometry g = benchmark_slab_geometry(9, 9, 24, 24);
    Slab slab = Slab::allocate(g);
    const Rgba8 colour{37, 140, 201, 255};
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i)
            std::fill(slab.mutable_node_image(i, k), slab.mutable_node_image(i, k) + g.node_pixels(), colour);
    std::vector<Slab> slabs;
    slabs.push_back(std::move(slab));
    const LightField lf(std::move(slabs));
    std::string gl_reason;
    const bool gl = gl_usable(&gl_reason);
    for (const Camera& view : {off_axis_view({32, 24}), wide_view({32, 24})})
        for (double focal : {0.0, -0.4})
            for (double aperture : {1.5, 3.0}) {
                const Camera c = with_lens(view, focal, aperture);
                for (Basis b : all_bases) {
                    std::vector<std::string> ms = methods();
                    if (gl) ms.push_back("gl_filtered");
                    for (const std::string& m : ms) {
                        if (m == "gl" && !gl) continue;
                        MethodOptions filtered;
                        if (m == "gl_filtered") filtered.set("texture-filter", 1);
                        const Image img = render(lf, m == "gl_filtered" ? "gl" : m, b, c, filtered);
                        std::int64_t covered = 0;
                        for (int y = 0; y < img.height(); ++y)
                            for (int x = 0; x < img.width(); ++x) {
                                const Rgba8 p = img.at(x, y);
                                if (p.a == 0) continue;
                                ++covered;
                                ASSERT_TRUE(p.r == colour.r && p.g == colour.g && p.b == colour.b && p.a == colour.a)
                                    << m << " " << basis_name(b) << " focal " << focal << " aperture " << aperture
                                    << " at " << x << "," << y << ": " << int(p.r) << " " << int(p.g) << " " << int(p.b)
                                    << " " << int(p.a);
                            }
                        EXPECT_GT(covered, 0) << m;
                    }
                    const Image ref = reconstruct_reference(lf, b, c);
                    for (int y = 0; y < ref.height(); ++y)
                        for (int x = 0; x < ref.width(); ++x)
                            if (ref.at(x, y).a) {
                                const Rgba8 p = ref.at(x, y);
                                ASSERT_TRUE(p.r == colour.r && p.g == colour.g && p.b == colour.b && p.a == colour.a)
                                    << "reference " << basis_name(b) << " at " << x << "," << y;
                            }
                }
            }
    if (!gl) std::printf("[ SKIP ] gl: %s\n", gl_reason.c_str());
}

namespace {

/// A smoothly textured rectangle at z = z0 (slab space of the benchmark slab, world = slab space), wider than every
/// ray of the light field and the views reaches.
Scene plane_scene(double z0) {
    Scene scene;
    Texture t;
    t.kind = Texture::Kind::waves;
    t.colour_a = {0.45, 0.4, 0.35};
    t.colour_b = {0.25, 0.2, 0.3};
    t.frequency = {1.3, 1.1, 0};
    t.phase = {0.3, 1.1, 0};
    scene.add_rectangle(-6, 6, -6, 6, z0, t);
    scene.set_light({0, 0, 1}, 0.3, 0.7);
    return scene;
}

} // namespace

// The issue's must-reach: a textured plane at z0 != 0 reconstructs its ray-traced truth within 2 levels from off-axis
// views with the focal plane at z0 (and is far off without it).
TEST(Lens, TexturedPlaneOffTheUvPlaneIsSharpWithTheFocalPlaneOnIt) {
    WorkerPool pool(2);
    for (double z0 : {-0.5, 0.35}) {
        const Scene scene = plane_scene(z0);
        const LightField lf = synthesize_light_field(scene, {benchmark_slab_geometry(9, 9, 96, 96)}, pool);
        const std::vector<Camera> views = {
            Camera::look_at({0.35, -0.25, 2.9}, {0.05, 0.05, 0}, {0, 1, 0}, 30, 64, 64),
            Camera::look_at({-0.5, 0.3, 2.4}, {-0.1, 0, 0}, {0.1, 1, 0}, 34, 64, 64),
        };
        for (const Camera& view : views) {
            const Image truth = render_truth(scene, view, pool);
            for (Basis b : {Basis::bilinear, Basis::cubic, Basis::linear}) {
                const CoveredDifference in_focus =
                    rgb_difference_where_covered(render(lf, "rt", b, with_lens(view, z0, 0)), truth);
                const CoveredDifference plain = rgb_difference_where_covered(render(lf, "rt", b, view), truth);
                std::printf("[ PLANE ] z0 %5.2f %-8s: with --focal-plane z0 worst %d levels over %lld pixels, "
                            "without %d\n",
                            z0, basis_name(b), in_focus.worst, (long long)in_focus.covered, plain.worst);
                EXPECT_GT(in_focus.covered, 1000);
                EXPECT_LE(in_focus.worst, 2) << basis_name(b) << " z0 " << z0;
                EXPECT_GT(plain.worst, 2) << "the plane should be out of focus without the focal plane";
            }
        }
    }
}

// rt against the reference reconstruction, sw and gl against rt, through a focal plane and apertures.
TEST(Lens, MethodsAgreeThroughTheLens) {
    const LightField lf = smooth_light_field({benchmark_slab_geometry(9, 9, 32, 32)});
    std::string gl_reason;
    const bool gl = gl_usable(&gl_reason);
    for (const Camera& view : {off_axis_view({48, 40}), rolled_view({48, 40})})
        for (const auto& [focal, aperture] :
             std::vector<std::pair<double, double>>{{-0.3, 0}, {0.4, 0}, {0, 2}, {-0.3, 2.5}})
            for (Basis b : all_bases) {
                const Camera c = with_lens(view, focal, aperture);
                const Image rt = render(lf, "rt", b, c);
                const Image ref = reconstruct_reference(lf, b, c);
                EXPECT_EQ(coverage_mismatches(rt, ref), 0);
                EXPECT_LE(max_channel_difference(rt, ref), 1) << basis_name(b) << " " << focal << " " << aperture;
                const Image sw = render(lf, "sw", b, c);
                EXPECT_EQ(coverage_mismatches(sw, rt), 0);
                const double p_sw = psnr(sw, rt);
                double p_gl = INFINITY, p_filtered = INFINITY;
                if (gl) {
                    const Image g = render(lf, "gl", b, c);
                    EXPECT_EQ(coverage_mismatches(g, rt), 0);
                    EXPECT_LE(max_channel_difference(g, rt), 1) << "gl " << basis_name(b);
                    p_gl = psnr(g, rt);
                    // The filtered path: the lens's per-node lookups interpolated, the texture unit filtering
                    // (measured 54.8-60.3 dB, within one level).
                    MethodOptions filtered;
                    filtered.set("texture-filter", 1);
                    const Image f = render(lf, "gl", b, c, filtered);
                    EXPECT_EQ(coverage_mismatches(f, rt), 0);
                    EXPECT_LE(max_channel_difference(f, rt), 1) << "gl texture-filter " << basis_name(b);
                    p_filtered = psnr(f, rt);
                    EXPECT_GE(p_filtered, 51.5) << "gl texture-filter " << basis_name(b);
                }
                std::printf("[ LENS ] %-8s focal %5.2f aperture %3.1f: sw vs rt %6.2f dB, gl vs rt %6.2f dB, "
                            "filtered %6.2f dB\n",
                            basis_name(b), focal, aperture, p_sw, p_gl, p_filtered);
                // Measured 39.0-49.3 dB (constant: its widened box jumps inside the warp's texels) and 54.6-56.9 dB.
                EXPECT_GE(p_sw, b == Basis::constant ? 36.0 : 51.0) << basis_name(b);
            }
    if (!gl) std::printf("[ SKIP ] gl: %s\n", gl_reason.c_str());
}

TEST(Lens, CameraJsonCarriesTheLensAndRefusesBadValues) {
    Camera c = with_lens(off_axis_view({16, 16}), -0.25, 2.5);
    const Camera back = camera_from_json(camera_to_json(c), "test");
    EXPECT_EQ(back.focal_plane_z, -0.25);
    EXPECT_EQ(back.aperture, 2.5);
    EXPECT_FALSE(camera_to_json(off_axis_view({16, 16})).contains("aperture")); // paths without a lens read as before
    nlohmann::json j = camera_to_json(c);
    j["aperture"] = 0.5;
    EXPECT_THROW(camera_from_json(j, "cam.json"), Error);
    j["aperture"] = "wide";
    EXPECT_THROW(camera_from_json(j, "cam.json"), Error);
    // A focal plane on the ST plane never reaches the UV plane.
    const LightField lf = smooth_light_field({benchmark_slab_geometry(4, 4, 8, 8)});
    EXPECT_THROW(render(lf, "rt", Basis::bilinear, with_lens(off_axis_view({16, 16}), 1.0, 0)), Error);
    const TempFolder dir;
    const CliResult r = run_cli("render /nonexistent.h5 --eye 0,0,3 --look-at 0,0,0 --size 8x8 --aperture 0.5 -o '" +
                                dir.file("x.png") + "'");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("--aperture 0.5"), std::string::npos) << r.output;
}

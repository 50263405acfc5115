// SPDX-License-Identifier: MIT
// Depth maps: the container's optional depth dataset (round trip, hostile datasets), synth's ray-traced depth, and
// rt's depth-corrected reconstruction against ray-traced truth.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/depth/plane_sweep_depth.h"
#include "lumigraph/io/container.h"
#include "lumigraph/render/cpu/depth_corrected_reconstruction.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/synthesize.h"
#include "lumigraph/synth/truth.h"
#include "support/cli_run.h"
#include "support/errors.h"
#include "support/gl.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <tuple>

namespace lumigraph {
namespace {

constexpr double plane_z = -0.4;

/// One plane at z of waves of `frequency` (per slab unit along x, y), `half_width` to each side of the axis.
Scene waves_plane(double z, Vec3 frequency, double half_width = 4) {
    Scene scene;
    Texture t;
    t.kind = Texture::Kind::waves;
    t.colour_a = {0.5, 0.45, 0.5};
    t.colour_b = {0.3, -0.25, 0.2};
    t.frequency = frequency;
    scene.add_rectangle(-half_width, half_width, -half_width, half_width, z, t);
    return scene;
}

/// One smoothly textured plane at z, far wider than the benchmark slab sees.
Scene plane_scene_at(double z) {
    return waves_plane(z, {2.0, 3.0, 0});
}

LightField plane_light_field(int ns, int nu, bool with_depth) {
    WorkerPool pool(2);
    return synthesize_light_field(plane_scene_at(plane_z), {benchmark_slab_geometry(ns, ns, nu, nu)}, pool, {},
                                  with_depth);
}

bool same_depth(const Slab& a, const Slab& b) {
    if (a.has_depth() != b.has_depth()) return false;
    if (!a.has_depth()) return true;
    return std::memcmp(a.depth(), b.depth(), a.geometry().sample_count() * sizeof(float)) == 0;
}

TEST(DepthMap, SynthStoresTheRayTracedDepthOfEverySample) {
    const LightField lf = plane_light_field(4, 16, true);
    ASSERT_TRUE(lf.slab(0).has_depth());
    for (std::size_t n = 0; n < lf.slab(0).geometry().sample_count(); ++n)
        ASSERT_NEAR(lf.slab(0).depth()[n], plane_z, 1e-5) << n;
    // A miss is unknown depth: a plane too small to fill the views.
    Scene small;
    small.add_rectangle(-0.2, 0.2, -0.2, 0.2, -0.3, Texture{});
    WorkerPool pool(1);
    const LightField part = synthesize_light_field(small, {benchmark_slab_geometry(2, 2, 8, 8)}, pool, {}, true);
    int unknown = 0;
    for (std::size_t n = 0; n < part.slab(0).geometry().sample_count(); ++n)
        unknown += std::isnan(part.slab(0).depth()[n]);
    EXPECT_GT(unknown, 0);
    EXPECT_LT(unknown, int(part.slab(0).geometry().sample_count()));
}

TEST(DepthMap, RoundTripsThroughTheContainerRawAndCompressed) {
    test::TempFolder dir;
    const LightField lf = plane_light_field(3, 8, true);
    write_light_field(dir.file("d.h5"), lf);
    const ContainerInfo info = read_container_info(dir.file("d.h5"));
    EXPECT_EQ(info.schema_version, 2);
    ASSERT_EQ(info.slab_has_depth.size(), 1u);
    EXPECT_TRUE(info.slab_has_depth[0]);
    const LightField back = read_light_field(dir.file("d.h5"));
    EXPECT_TRUE(same_depth(lf.slab(0), back.slab(0)));

    WorkerPool pool(1);
    write_compressed_light_field(dir.file("c.h5"), {encode_bc1(lf.slab(0), Bc1Options{}, pool)});
    EXPECT_TRUE(read_container_info(dir.file("c.h5")).slab_has_depth[0]);
    EXPECT_TRUE(same_depth(lf.slab(0), read_light_field(dir.file("c.h5")).slab(0)));

    // Without depth the file stays what it was: version 1, no depth.
    write_light_field(dir.file("n.h5"), plane_light_field(3, 8, false));
    const ContainerInfo plain = read_container_info(dir.file("n.h5"));
    EXPECT_EQ(plain.schema_version, 1);
    EXPECT_FALSE(plain.slab_has_depth[0]);
    EXPECT_FALSE(read_light_field(dir.file("n.h5")).slab(0).has_depth());

    const test::CliResult r = test::run_cli("info '" + dir.file("d.h5") + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("depth           float32 [3, 3, 8, 8] (slab-space z per sample), ray-traced"),
              std::string::npos)
        << r.output;
}

/// Replaces /slabs/0/depth of `path` by a float32 dataset of `dims` filled with `value`.
void replace_depth(const std::string& path, std::vector<hsize_t> dims, float value, hid_t type = H5T_NATIVE_FLOAT) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t group = H5Gopen2(file, "/slabs/0", H5P_DEFAULT);
    if (H5Lexists(group, "depth", H5P_DEFAULT) > 0) H5Ldelete(group, "depth", H5P_DEFAULT);
    const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
    const hid_t ds = H5Dcreate2(group, "depth", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::size_t n = 1;
    for (hsize_t d : dims) n *= d;
    std::vector<float> values(n, 0.0f);
    if (n > 5) values[5] = value;
    H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(ds);
    H5Sclose(space);
    H5Gclose(group);
    H5Fclose(file);
}

void expect_refused(const std::string& path, const std::string& what) {
    try {
        read_light_field(path);
        ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(path), std::string::npos) << m;
        EXPECT_NE(m.find("/slabs/0/depth"), std::string::npos) << m;
        EXPECT_NE(m.find(what), std::string::npos) << m;
    }
}

TEST(DepthMap, HostileDepthDatasetsAreRefusedNamingTheFile) {
    test::TempFolder dir;
    const std::string path = dir.file("h.h5");
    const LightField lf = plane_light_field(3, 8, true);
    const auto fresh = [&] { write_light_field(path, lf); };
    fresh();
    replace_depth(path, {3, 3, 8, 7}, 0);
    expect_refused(path, "shape [3, 3, 8, 7], expected [3, 3, 8, 8]");
    fresh();
    replace_depth(path, {3, 3, 8, 8, 1}, 0);
    expect_refused(path, "shape [3, 3, 8, 8, 1]");
    fresh();
    replace_depth(path, {3, 3, 8, 8}, INFINITY);
    expect_refused(path, "is inf");
    fresh();
    replace_depth(path, {3, 3, 8, 8}, 1.0f); // on the ST plane: no node sees it
    expect_refused(path, "is 1, expected NaN (unknown) or a finite z");
    fresh();
    replace_depth(path, {3, 3, 8, 8}, -1e30f);
    expect_refused(path, "expected NaN (unknown) or a finite z");
    fresh();
    replace_depth(path, {3, 3, 8, 8}, 0, H5T_NATIVE_INT);
    expect_refused(path, "integer values, expected float32");
    // NaN is unknown depth, not an error.
    fresh();
    replace_depth(path, {3, 3, 8, 8}, NAN);
    EXPECT_TRUE(std::isnan(read_light_field(path).slab(0).depth()[5]));
    // A depth map in a version-1 file is refused by version (its writer did not know the dataset).
    write_light_field(path, plane_light_field(3, 8, false));
    replace_depth(path, {3, 3, 8, 8}, 0);
    expect_refused(path, "needs schema version 2");
}

TEST(DepthMap, TheDepthMapsOriginTravelsWithThem) {
    // synth's maps are ray-traced, the plane sweep's estimated; the container keeps it raw and compressed, and a
    // depth dataset without the attribute (an older file, another tool's) is of unknown origin.
    test::TempFolder dir;
    const LightField traced = plane_light_field(3, 8, true);
    EXPECT_EQ(traced.depth_origin(), DepthOrigin::ray_traced);
    WorkerPool pool(2);
    PlaneSweepOptions sweep;
    sweep.min_disparity = -1;
    sweep.max_disparity = 1;
    const LightField estimated = with_estimated_depth(plane_light_field(3, 8, false), sweep, pool);
    EXPECT_EQ(estimated.depth_origin(), DepthOrigin::estimated);
    EXPECT_EQ(plane_light_field(3, 8, false).depth_origin(), DepthOrigin::unknown);
    for (const LightField* lf : {&traced, &estimated}) {
        write_light_field(dir.file("o.h5"), *lf);
        EXPECT_EQ(read_container_info(dir.file("o.h5")).slab_depth_origins[0], lf->depth_origin());
        EXPECT_EQ(read_light_field(dir.file("o.h5")).depth_origin(), lf->depth_origin());
        write_compressed_light_field(dir.file("oc.h5"), {encode_bc1(lf->slab(0), Bc1Options{}, pool)});
        EXPECT_EQ(read_light_field(dir.file("oc.h5")).depth_origin(), lf->depth_origin());
    }
    write_light_field(dir.file("u.h5"), traced);
    replace_depth(dir.file("u.h5"), {3, 3, 8, 8}, 0);
    EXPECT_EQ(read_light_field(dir.file("u.h5")).depth_origin(), DepthOrigin::unknown);
    // A name that is no origin: one clear refusal.
    const hid_t file = H5Fopen(dir.file("u.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t ds = H5Dopen2(file, "/slabs/0/depth", H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(ds, "origin", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, "guessed");
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(ds);
    H5Fclose(file);
    expect_refused(dir.file("u.h5"), "'guessed', expected 'ray-traced', 'estimated' or 'unknown'");
}

Image render_with(const char* method, const LightField& lf, const Camera& camera, DepthSource depth,
                  Basis basis = Basis::bilinear, int threads = 2, int vote_radius = default_depth_vote_radius) {
    RenderOptions options;
    options.depth = depth;
    options.basis = basis;
    options.depth_vote_radius = vote_radius;
    WorkerPool pool(threads);
    Image out;
    make_renderer(method, lf, options, pool)->render(camera, out);
    return out;
}

Image render_rt(const LightField& lf, const Camera& camera, DepthSource depth, int threads = 2) {
    return render_with("rt", lf, camera, depth, Basis::bilinear, threads);
}

Camera off_axis_view() {
    return Camera::look_at({0.35, -0.25, 2.4}, {0.05, 0.02, 0}, {0, 1, 0}, 20, 96, 96);
}

TEST(DepthMap, PlaneDepthIsTodaysRtBitForBit) {
    const LightField with = plane_light_field(5, 32, true), without = plane_light_field(5, 32, false);
    const Camera view = off_axis_view();
    const Image a = render_rt(with, view, DepthSource::plane), b = render_rt(without, view, DepthSource::plane);
    EXPECT_EQ(test::max_channel_difference(a, b), 0);
    EXPECT_EQ(a.width(), 96);
    EXPECT_THROW(render_rt(without, view, DepthSource::stored), Error);
}

TEST(DepthMap, StoredDepthReconstructsAPlaneOffTheUvPlaneExactly) {
    const LightField lf = plane_light_field(8, 128, true);
    const Camera view = off_axis_view();
    WorkerPool pool(2);
    const Image truth = render_truth(plane_scene_at(plane_z), view, pool);
    const Image corrected = render_rt(lf, view, DepthSource::stored);
    const Image plain = render_rt(lf, view, DepthSource::plane);
    ASSERT_EQ(test::pixels_unlike(corrected, Rgba8{}), std::int64_t(view.width) * view.height);
    EXPECT_LE(test::max_channel_difference(corrected, truth), 2);
    EXPECT_GT(test::max_channel_difference(plain, truth), 6); // the oracle can fail: the plane alone is far off
    // rt's depth path is the oracle's per-ray reconstruction (its slab cameras mapped once per block: rounding).
    EXPECT_LE(test::max_channel_difference(corrected, reconstruct_reference_with_depth(lf, Basis::bilinear, view)), 1);
    EXPECT_EQ(test::max_channel_difference(corrected, render_rt(lf, view, DepthSource::stored, 1)), 0);
    // The depth path has no lens: a focal plane or an aperture is refused, not silently dropped.
    Camera lensed = view;
    lensed.aperture = 2;
    EXPECT_THROW(render_rt(lf, lensed, DepthSource::stored), Error);
    lensed = view;
    lensed.focal_plane_z = -0.2;
    EXPECT_THROW(render_rt(lf, lensed, DepthSource::stored), Error);
}

TEST(DepthMap, SwAndGlReconstructAPlaneOffTheUvPlaneAsRtDoes) {
    const LightField lf = plane_light_field(8, 128, true);
    const Camera view = off_axis_view();
    WorkerPool pool(2);
    const Image truth = render_truth(plane_scene_at(plane_z), view, pool);
    std::string no_gl;
    const bool gl = test::gl_usable(&no_gl);
    // sw: the bilinear warp's own error on the plane's waves; gl: rt's fragments in float.
    for (const auto& [method, to_truth, to_rt] : {std::tuple{"sw", 3, 3}, std::tuple{"gl", 2, 1}}) {
        if (std::string(method) == "gl" && !gl) {
            std::printf("[ SKIPPED ] gl: %s\n", no_gl.c_str());
            continue;
        }
        for (Basis basis : {Basis::constant, Basis::bilinear, Basis::cubic}) {
            SCOPED_TRACE(std::string(method) + " " + basis_name(basis));
            const Image image = render_with(method, lf, view, DepthSource::stored, basis);
            ASSERT_EQ(test::pixels_unlike(image, Rgba8{}), std::int64_t(view.width) * view.height);
            EXPECT_LE(test::max_channel_difference(image, truth), to_truth);
            EXPECT_LE(test::max_channel_difference(image, render_with("rt", lf, view, DepthSource::stored, basis)),
                      to_rt);
            EXPECT_GT(test::max_channel_difference(render_with(method, lf, view, DepthSource::plane, basis), truth), 6);
            EXPECT_EQ(test::max_channel_difference(image, render_with(method, lf, view, DepthSource::stored, basis, 1)),
                      0);
        }
        Camera lensed = view;
        lensed.aperture = 2;
        EXPECT_THROW(render_with(method, lf, lensed, DepthSource::stored), Error);
    }
}

/// A textured card at z = -0.1 in front of a textured wall at z = -0.45: silhouettes on every side.
Scene card_scene() {
    Scene scene;
    Texture wall;
    wall.kind = Texture::Kind::waves;
    wall.colour_a = {0.25, 0.3, 0.6};
    wall.colour_b = {0.1, 0.1, -0.15};
    wall.frequency = {1.5, 2.5, 0};
    scene.add_rectangle(-4, 4, -4, 4, -0.45, wall);
    Texture card;
    card.kind = Texture::Kind::waves;
    card.colour_a = {0.85, 0.6, 0.2};
    card.colour_b = {0.1, -0.2, 0.05};
    card.frequency = {3.0, 2.0, 0};
    scene.add_rectangle(-0.37, 0.29, -0.31, 0.42, -0.1, card);
    return scene;
}

/// The card scene's 16x16x96x96 light field with its ray-traced depth, an off-axis view of it and that view's truth.
struct CardView {
    LightField lf;
    Camera view;
    Image truth;
};

CardView card_view() {
    WorkerPool pool(2);
    const Scene scene = card_scene();
    CardView c;
    c.lf = synthesize_light_field(scene, {benchmark_slab_geometry(16, 16, 96, 96)}, pool, {}, true);
    c.view = Camera::look_at({0.3, -0.2, 2.6}, {0, 0, -0.2}, {0, 1, 0}, 30, 96, 96);
    c.truth = render_truth(scene, c.view, pool);
    return c;
}

TEST(DepthMap, SilhouettesAreWhereTheRayTracedTruthHasThem) {
    const CardView card = card_view();
    const LightField& lf = card.lf;
    const Camera& view = card.view;
    const Image& truth = card.truth;
    const double plain = psnr(render_rt(lf, view, DepthSource::plane), truth);
    const double rt = psnr(render_rt(lf, view, DepthSource::stored), truth);
    const double sw = psnr(render_with("sw", lf, view, DepthSource::stored), truth);
    RecordProperty("psnr_plain", std::to_string(plain));
    RecordProperty("psnr_rt", std::to_string(rt));
    RecordProperty("psnr_sw", std::to_string(sw));
    // Measured: plain 31.0 dB, rt 32.8, sw 31.8. Taking the winner of the vote whole, however split, put the card's
    // edges a sample off along whole columns: 30.7 dB, below plain.
    EXPECT_GT(rt, plain + 1.5) << plain << " dB without depth";
    EXPECT_GT(rt, 32.3) << "rt with depth";
    EXPECT_GT(sw, rt - 1.5) << "sw with depth, rt " << rt;
    // The oracle's per-ray reconstruction is rt's, to rounding.
    EXPECT_LE(test::max_channel_difference(render_rt(lf, view, DepthSource::stored),
                                           reconstruct_reference_with_depth(lf, Basis::bilinear, view)),
              1);
}

TEST(DepthMap, AWiderVotePlacesExactSilhouettesCloser) {
    // The nodes see an edge at different phases; more of them place it closer (docs/depth.md, "Vote"). The card
    // scene's ray-traced depth maps are exact, so every voter is right about its own samples.
    const CardView card = card_view();
    const LightField& lf = card.lf;
    const Camera& view = card.view;
    const Image& truth = card.truth;
    double by_radius[5] = {};
    for (int r : {1, 2, 4}) {
        const Image rt = render_with("rt", lf, view, DepthSource::stored, Basis::bilinear, 2, r);
        by_radius[r] = psnr(rt, truth);
        RecordProperty("psnr_vote_" + std::to_string(r), std::to_string(by_radius[r]));
        std::printf("[ VOTE ] radius %d: %.2f dB\n", r, by_radius[r]);
        EXPECT_LE(test::max_channel_difference(rt, reconstruct_reference_with_depth(lf, Basis::bilinear, view, {}, r)),
                  1)
            << "radius " << r;
        // gl takes rt's depths (its depth film), to float rounding; sw follows the option in its intermediate.
        if (test::gl_usable(nullptr)) {
            EXPECT_GT(psnr(render_with("gl", lf, view, DepthSource::stored, Basis::bilinear, 2, r), rt), 55)
                << "radius " << r;
        }
        const Image sw = render_with("sw", lf, view, DepthSource::stored, Basis::bilinear, 2, r);
        EXPECT_GT(psnr(sw, rt), 30) << "radius " << r;
        if (r != default_depth_vote_radius) {
            EXPECT_GT(test::max_channel_difference(sw, render_with("sw", lf, view, DepthSource::stored)), 0)
                << "sw ignores radius " << r;
        }
    }
    // Measured: 32.19 dB (radius 1), 32.85 (2, the default), 35.29 (4).
    EXPECT_GT(by_radius[2], by_radius[1] + 0.3);
    EXPECT_GT(by_radius[4], by_radius[2] + 1.5);
    // Out of range: one clear refusal, whatever the depth source.
    for (int r : {-1, max_depth_vote_radius + 1})
        for (DepthSource d : {DepthSource::stored, DepthSource::plane})
            EXPECT_THROW(render_with("rt", lf, view, d, Basis::bilinear, 2, r), Error) << r;
}

TEST(DepthMap, TheDefaultVoteFollowsTheDepthMapsOrigin) {
    // Ray-traced maps take the wider vote, 4; the same maps of unknown origin (or estimated ones) take 2.
    const CardView card = card_view();
    ASSERT_EQ(card.lf.depth_origin(), DepthOrigin::ray_traced);
    std::vector<Slab> slabs = card.lf.slabs();
    slabs[0].set_depth(slabs[0].shared_depth(), DepthOrigin::unknown, "test");
    const LightField unknown(std::move(slabs));
    for (const char* method : {"rt", "sw"}) {
        SCOPED_TRACE(method);
        const Image wide = render_with(method, card.lf, card.view, DepthSource::stored, Basis::bilinear, 2, 4);
        const Image narrow = render_with(method, card.lf, card.view, DepthSource::stored, Basis::bilinear, 2, 2);
        ASSERT_GT(test::max_channel_difference(wide, narrow), 0);
        EXPECT_EQ(
            render_with(method, card.lf, card.view, DepthSource::stored, Basis::bilinear, 2, auto_depth_vote_radius),
            wide);
        EXPECT_EQ(
            render_with(method, unknown, card.view, DepthSource::stored, Basis::bilinear, 2, auto_depth_vote_radius),
            narrow);
    }
    EXPECT_EQ(RenderOptions{}.depth_vote_radius, auto_depth_vote_radius);
    EXPECT_EQ(depth_vote_radius_for(DepthOrigin::estimated), default_depth_vote_radius);
}

TEST(DepthMap, NoisyDepthMapsStillRenderTheSurface) {
    // Estimated depth maps are noisy and never NaN; noise beyond the same-surface tolerance (0.03 st_z) splits every
    // vote. The ray must still get the surface, not a miss (a black pixel) nor a blend towards one.
    const LightField lf = test::with_noisy_depth(plane_light_field(8, 128, true), 0.2f, 7);
    const Camera view = off_axis_view();
    WorkerPool pool(2);
    const Image truth = render_truth(plane_scene_at(plane_z), view, pool);
    for (const char* method : {"rt", "sw"}) {
        SCOPED_TRACE(method);
        const Image image = render_with(method, lf, view, DepthSource::stored);
        EXPECT_EQ(test::pixels_with_alpha(image), std::int64_t(view.width) * view.height); // opaque: no miss
        EXPECT_GT(psnr(image, truth), psnr(render_with(method, lf, view, DepthSource::plane), truth));
    }
}

TEST(DepthMap, ASurfaceFarBehindTheUvPlaneIsNoMiss) {
    // Depth maps may hold surfaces up to 1e6 st_z behind the UV plane; none of them may be taken for a miss.
    const Scene scene = waves_plane(-600, {0.002, 0.003, 0}, 1e5);
    WorkerPool pool(2);
    const LightField lf = synthesize_light_field(scene, {benchmark_slab_geometry(6, 6, 32, 32)}, pool, {}, true);
    ASSERT_NEAR(lf.slab(0).depth()[0], -600, 1e-2);
    const Camera view = Camera::look_at({0.3, -0.2, 2.4}, {0, 0, 0}, {0, 1, 0}, 20, 48, 48);
    for (const char* method : {"rt", "sw"}) {
        SCOPED_TRACE(method);
        const Image image = render_with(method, lf, view, DepthSource::stored);
        EXPECT_EQ(test::pixels_with_alpha(image), std::int64_t(view.width) * view.height);
        EXPECT_LE(test::max_channel_difference(image, render_truth(scene, view, pool)), 3);
    }
}

/// Of the estimated samples at least `border` samples inside their node image (shifted neighbours clamp at the
/// edges), how many there are and how many lie more than 0.02 off z = plane_z.
struct OffPlane {
    int samples = 0, off = 0;
};
OffPlane off_plane(const std::vector<float>& depth, const SlabGeometry& g, int border) {
    OffPlane r;
    for (std::size_t n = 0; n < depth.size(); ++n) {
        const std::size_t pixel = n % g.node_pixels();
        const int j = int(pixel % std::size_t(g.nu)), l = int(pixel / std::size_t(g.nu));
        if (j < border || l < border || j >= g.nu - border || l >= g.nv - border) continue;
        ++r.samples;
        r.off += std::fabs(depth[n] - plane_z) > 0.02;
    }
    return r;
}

TEST(DepthMap, PlaneSweepRecoversAKnownPlanesDepth) {
    const Scene scene = waves_plane(plane_z, {1.1, 1.7, 0}); // periods of 15-30 samples: no second match
    WorkerPool pool(2);
    const LightField lf = synthesize_light_field(scene, {benchmark_slab_geometry(6, 6, 64, 64)}, pool);
    const std::vector<std::vector<float>> depth = estimate_depth_plane_sweep(lf, PlaneSweepOptions{}, pool);
    ASSERT_EQ(depth.size(), 1u);
    const SlabGeometry& g = lf.slab(0).geometry();
    const OffPlane one = off_plane(depth[0], g, 6);
    EXPECT_LT(one.off, one.samples / 100) << one.off << " of " << one.samples << " samples more than 0.02 off";
    // Two baselines: the same plane (over the samples away from the edges, where the far neighbours, shifted twice
    // as far, still overlap). Whether they are finer is measured on HCI against its ground truth (docs/depth.md).
    PlaneSweepOptions two;
    two.baselines = 2;
    const std::vector<float> finer = estimate_depth_plane_sweep(lf, two, pool)[0];
    const OffPlane inner = off_plane(finer, g, 12);
    EXPECT_LT(inner.off, inner.samples / 100) << inner.off << " of " << inner.samples;
    two.baselines = 3;
    EXPECT_THROW(estimate_depth_plane_sweep(lf, two, pool), Error);
    // The estimated maps render the plane as the ray-traced ones do.
    const LightField estimated = with_estimated_depth(lf, PlaneSweepOptions{}, pool);
    const Camera view = off_axis_view();
    EXPECT_LE(test::pixels_off_by_more_than(render_rt(estimated, view, DepthSource::stored),
                                            render_truth(scene, view, pool), 6),
              view.width * view.height / 100);
}

/// Samples whose estimate (`options`) is more than 0.03 off the ray-traced depth stored in `lf`'s one slab.
int samples_off_the_depth(const LightField& lf, const PlaneSweepOptions& options, WorkerPool& pool) {
    const std::vector<float> depth = estimate_depth_plane_sweep(lf, options, pool)[0];
    const float* truth = lf.slab(0).depth();
    int count = 0;
    for (std::size_t n = 0; n < depth.size(); ++n) count += std::fabs(depth[n] - truth[n]) > 0.03;
    return count;
}

/// Expects `better` to leave under 3/4 of the samples that `base` leaves off the ray-traced depth; records both.
void expect_closer_to_the_truth(const LightField& lf, const PlaneSweepOptions& base, const PlaneSweepOptions& better,
                                WorkerPool& pool, const std::string& what) {
    const int base_off = samples_off_the_depth(lf, base, pool), better_off = samples_off_the_depth(lf, better, pool);
    ::testing::Test::RecordProperty("off_without_" + what, base_off);
    ::testing::Test::RecordProperty("off_with_" + what, better_off);
    EXPECT_LT(better_off, base_off * 3 / 4) << what << ": " << better_off << " samples off, " << base_off << " without";
}

PlaneSweepOptions with_truncation(PlaneSweepOptions o, double truncation) {
    o.truncation = truncation;
    return o;
}

/// The card before a wall, 8x8x64x64, with its ray-traced depth.
LightField card_light_field(WorkerPool& pool) {
    return synthesize_light_field(card_scene(), {benchmark_slab_geometry(8, 8, 64, 64)}, pool, {}, true);
}

TEST(DepthMap, ShiftableWindowsPlaceDepthEdgesCloserToTheTruth) {
    // A card before a wall: a plain window that straddles the card's silhouette gives the card's depth to wall samples
    // beside it (edge fattening); the best window within the radius keeps them on the wall.
    WorkerPool pool(2);
    const LightField lf = card_light_field(pool);
    PlaneSweepOptions plain;
    plain.window = 7;
    PlaneSweepOptions shifted = plain;
    shifted.shift_radius = 3;
    expect_closer_to_the_truth(lf, plain, shifted, pool, "shiftable_windows");
    shifted.shift_radius = 4; // a window of 7 shifted by 4 would no longer hold the sample
    EXPECT_THROW(estimate_depth_plane_sweep(lf, shifted, pool), Error);
}

TEST(DepthMap, TruncatedCostsKeepOccludedSamplesFromOutvotingTheWindow) {
    // The card before a wall again, with a small window: at the card's silhouette one neighbour sees the wall where
    // the node sees the card; untruncated, that one large difference decides the window's sum.
    WorkerPool pool(2);
    const LightField lf = card_light_field(pool);
    for (const int baselines : {1, 2}) { // the far neighbours' costs are capped too
        PlaneSweepOptions o;
        o.window = 3;
        o.baselines = baselines;
        expect_closer_to_the_truth(lf, o, with_truncation(o, 30), pool, fmt::format("truncation_{}", baselines));
    }
    // A cap at every difference's largest (3 x 255) is no cap: the same bits as none.
    PlaneSweepOptions plain;
    plain.window = 3;
    PlaneSweepOptions truncated = with_truncation(plain, 765);
    EXPECT_EQ(estimate_depth_plane_sweep(lf, truncated, pool)[0], estimate_depth_plane_sweep(lf, plain, pool)[0]);
    for (double bad : {-1.0, 0.5, 766.0, double(NAN), double(INFINITY)}) {
        truncated.truncation = bad;
        EXPECT_THROW(estimate_depth_plane_sweep(lf, truncated, pool), Error) << bad;
    }
}

TEST(DepthMap, PlaneSweepRecoversStripesThatVaryAlongOneAxisOnly) {
    // Horizontal stripes: the neighbours along s match at every depth, only those along t tell depths apart. The
    // better two of four neighbours (the rule before) were the s pair: depth from noise.
    const Scene scene = waves_plane(plane_z, {0, 1.3, 0});
    WorkerPool pool(2);
    const LightField lf = synthesize_light_field(scene, {benchmark_slab_geometry(6, 6, 64, 64)}, pool);
    const std::vector<float> depth = estimate_depth_plane_sweep(lf, PlaneSweepOptions{}, pool)[0];
    const SlabGeometry& g = lf.slab(0).geometry();
    const OffPlane stripes = off_plane(depth, g, 6);
    EXPECT_LT(stripes.off, stripes.samples / 50) << stripes.off << " of " << stripes.samples << " samples off";
}

TEST(DepthMap, CommandsEstimateRenderAndRefuseWithOneLine) {
    LUMIGRAPH_REQUIRE_CLI();
    test::TempFolder dir;
    const std::string in = dir.file("p.h5"), out = dir.file("e.h5");
    write_light_field(in, plane_light_field(4, 32, false));
    const std::string view = " --eye 0.3,-0.2,2.4 --look-at 0,0,0 --fov 20 --size 32x32 ";
    test::CliResult r = test::run_cli("render '" + in + "' --depth stored" + view + "-o '" + dir.file("x.png") + "'");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find(in + " has no depth maps"), std::string::npos) << r.output;
    r = test::run_cli("depth '" + in + "' --window 4 -o '" + out + "'");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("window 4 must be odd"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
    r = test::run_cli("depth '" + in + "' -o '" + out + "' --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(read_light_field(out).slab(0).has_depth());
    r = test::run_cli("render '" + out + "' --depth stored" + view + "-o '" + dir.file("x.png") + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = test::run_cli("render '" + out + "' --depth stored --method sw" + view + "-o '" + dir.file("y.png") + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::string no_gl;
    if (!test::gl_usable(&no_gl)) return; // (gl's own tests say why)
    r = test::run_cli("render '" + out + "' --depth stored --method gl" + view + "-o '" + dir.file("z.png") + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = test::run_cli("render '" + out + "' --depth stored --method gl --tiles 2" + view + "-o '" + dir.file("w.png") +
                      "'");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("tiles must be 1"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("w.png")));
}

} // namespace
} // namespace lumigraph

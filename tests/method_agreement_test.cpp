// SPDX-License-Identifier: MIT
// Every method of this build against `rt`, for every basis and the standard views of one slab and of a box of
// six, and eyes on or below an ST plane: the same covered pixels exactly (coverage masks and FrameStats::covered),
// colours within a measured PSNR; and, on an opaque light field, FrameStats::covered is the count of pixels that differ
// from the background.
#include "lumigraph/render/renderer_registry.h"
#include "support/gl.h"
#include "support/image_compare.h"
#include "support/light_fields.h"
#include "support/views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

enum class Layout { one_slab, box };

const char* layout_name(Layout l) {
    return l == Layout::one_slab ? "one_slab" : "box";
}

struct ViewCase {
    Layout layout;
    NamedView view;
};

void PrintTo(const ViewCase& v, std::ostream* os) {
    *os << layout_name(v.layout) << " " << v.view.name;
}

std::vector<SlabGeometry> geometries(Layout l) {
    return l == Layout::one_slab ? std::vector<SlabGeometry>{benchmark_slab_geometry(9, 9, 32, 32)}
                                 : box_slab_geometries(6, 6, 6, 24, 24);
}

std::vector<ViewCase> view_cases() {
    const Size s{48, 40};
    const SlabGeometry one = geometries(Layout::one_slab)[0];
    std::vector<ViewCase> cases = {
        {Layout::one_slab, {"on_axis", on_axis_view(s)}},
        {Layout::one_slab, {"off_axis", off_axis_view(s)}},
        {Layout::one_slab, {"rolled", rolled_view(s)}},
        {Layout::one_slab, {"wide", wide_view(s)}},
        {Layout::one_slab, {"oblique", oblique_view(s)}},
        {Layout::one_slab, {"film_plane", film_plane_view(one, {0.5, -0.3, 2.6}, s)}},
    };
    const char* box_names[] = {"front", "two_faces", "corner"};
    const std::vector<Camera> box = box_views(s);
    for (std::size_t n = 0; n < box.size(); ++n) cases.push_back({Layout::box, {box_names[n], box[n]}});
    // The eye on the ST plane or between the planes: every method covers these rays too (the slab rule).
    for (const NamedView& v : eye_anywhere_views())
        if (v.name != "beyond_the_st_plane") cases.push_back({Layout::one_slab, v});
    for (const NamedView& v : inside_box_views()) cases.push_back({Layout::box, v});
    return cases;
}

/// Every method, and gl's texture-filter path as "gl_filtered".
std::vector<std::string> method_names() {
    std::vector<std::string> names;
    for (const MethodSpec& m : renderer_methods()) {
        names.push_back(m.name);
        if (m.name == "gl") names.push_back("gl_filtered");
    }
    return names;
}

/// Smooth, opaque (alpha 255): every covered pixel differs from the background, whose alpha is 4.
const LightField& light_field(Layout l) {
    static const LightField one = smooth_light_field(geometries(Layout::one_slab));
    static const LightField box = smooth_light_field(geometries(Layout::box));
    return l == Layout::one_slab ? one : box;
}

const Rgba8 background{1, 2, 3, 4};

/// The least PSNR against rt that each method must reach: 3 dB below the worst measured over every basis and
/// view of the layout (llvmpipe, Mesa 22.3.6, for gl). gl computes what rt computes, in float on the GPU: it
/// differs from rt by at most one level, in up to 14% of the pixels (60.8 dB worst, on the film-plane
/// view; 65.8 dB on the box). sw reconstructs a sheared intermediate and warps it, at the resolution its rule picks
/// (docs/architecture.md, "sw"): within one level of rt here too, 56.1 dB worst on one slab, 56.7 dB on the box.
/// gl_filtered (texture-filter 1: interpolated indices, the texture unit's 8-bit bilinear filter) also covers exactly
/// what rt covers and stays within one level, in up to 64% of the pixels: 53.5 dB worst on one slab, 55.0 on the box.
double psnr_bound(const std::string& method, Layout l) {
    if (method == "gl") return l == Layout::one_slab ? 57.0 : 62.0;
    if (method == "gl_filtered") return l == Layout::one_slab ? 50.5 : 52.0;
    if (method == "sw") return l == Layout::one_slab ? 53.0 : 53.5;
    ADD_FAILURE() << "no PSNR bound for method " << method << ": measure it and add one";
    return INFINITY;
}

using Param = std::tuple<std::string, Basis, ViewCase>;

class MethodAgreement : public testing::TestWithParam<Param> {};

FrameStats render(const std::string& method, Basis basis, Layout l, const Camera& c, Image& out) {
    WorkerPool pool(2);
    RenderOptions o;
    o.basis = basis;
    o.background = background;
    if (method == "gl_filtered") o.method.set("texture-filter", 1);
    return make_renderer(method == "gl_filtered" ? "gl" : method, light_field(l), o, pool)->render(c, out);
}

std::string case_name(const testing::TestParamInfo<Param>& p) {
    const auto& [method, basis, view_case] = p.param;
    return method + "_" + basis_name(basis) + "_" + layout_name(view_case.layout) + "_" + view_case.view.name;
}

} // namespace

TEST_P(MethodAgreement, CoversWhatRtCoversAndMatchesItsColours) {
    const auto& [method, basis, view_case] = GetParam();
    if (method == "gl" || method == "gl_filtered") LUMIGRAPH_SKIP_WITHOUT_GL();
    const Camera& c = view_case.view.camera;
    Image got, want;
    const FrameStats stats = render(method, basis, view_case.layout, c, got);
    const FrameStats rt_stats = render("rt", basis, view_case.layout, c, want);

    // The oracle of the covered counter: the light field is opaque, so a pixel is covered exactly if it is
    // not the background.
    ASSERT_EQ(got.width(), c.width);
    ASSERT_EQ(got.height(), c.height);
    EXPECT_EQ(stats.pixels, std::int64_t(c.width) * c.height);
    EXPECT_EQ(stats.covered, pixels_unlike(got, background));
    EXPECT_GT(stats.covered, 0);
    if (method == "rt") return; // (rt against itself: nothing more to compare)

    EXPECT_EQ(coverage_mask(got, background), coverage_mask(want, background));
    EXPECT_EQ(stats.covered, rt_stats.covered);
    const double p = psnr(got, want);
    std::printf("[ PSNR ] %s vs rt %-8s %-8s %-10s %7.2f dB, max difference %d, %d of %d pixels differ\n",
                method.c_str(), basis_name(basis), layout_name(view_case.layout), view_case.view.name.c_str(), p,
                max_channel_difference(got, want), pixels_off_by_more_than(got, want, 0), c.width * c.height);
    EXPECT_GE(p, psnr_bound(method, view_case.layout));
    EXPECT_LE(max_channel_difference(got, want), 1);
}

INSTANTIATE_TEST_SUITE_P(EveryMethodBasisAndView, MethodAgreement,
                         testing::Combine(testing::ValuesIn(method_names()), testing::ValuesIn(all_bases),
                                          testing::ValuesIn(view_cases())),
                         case_name);

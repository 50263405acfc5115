// SPDX-License-Identifier: MIT
// The Renderer interface every method implements: submit/collect give the frames render() gives, in order and within
// max_in_flight(); sequences with size changes equal single renders; method options are checked against each
// method's declaration.
#include "lumigraph/core/error.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/renderer_registry.h"
#include "support/gl.h"
#include "support/light_fields.h"

#include <gtest/gtest.h>

using namespace lumigraph;

namespace {

LightField seeded_light_field(unsigned seed) {
    return test::noise_light_field({benchmark_slab_geometry(6, 6, 24, 24)}, seed);
}

/// Cameras of three sizes, so that sequences re-size the methods' buffers mid-way.
std::vector<Camera> mixed_cameras() {
    return {Camera::look_at({0.1, 0.05, 3.2}, {0, 0, 0}, {0, 1, 0}, 36, 40, 32),
            Camera::look_at({-0.2, 0.1, 3.0}, {0, 0, 0}, {0, 1, 0}, 36, 40, 32),
            Camera::look_at({0.2, -0.1, 3.4}, {0, 0, 0}, {0, 1, 0}, 30, 24, 24),
            Camera::look_at({0.0, 0.0, 3.1}, {0, 0, 0}, {0, 1, 0}, 36, 48, 40),
            Camera::look_at({0.3, 0.2, 2.9}, {0, 0, 0}, {0, 1, 0}, 36, 48, 40)};
}

std::vector<std::string> method_names() {
    std::vector<std::string> names;
    for (const MethodSpec& m : renderer_methods()) names.push_back(m.name);
    return names;
}

/// One case per method of this build; gl skips with the reason where no GL context can be made.
class RendererInterface : public testing::TestWithParam<std::string> {
  protected:
    void SetUp() override {
        if (GetParam() == "gl") LUMIGRAPH_SKIP_WITHOUT_GL();
    }
};

} // namespace

INSTANTIATE_TEST_SUITE_P(EveryMethod, RendererInterface, testing::ValuesIn(method_names()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

TEST_P(RendererInterface, SubmitAndCollectGiveTheFramesRenderGivesInOrder) {
    const LightField lf = seeded_light_field(3);
    WorkerPool pool(2);
    {
        const std::string method = GetParam();
        const auto single = make_renderer(method, lf, {Basis::bilinear, {}}, pool);
        std::vector<Image> want;
        for (const Camera& c : mixed_cameras()) {
            Image img;
            single->render(c, img);
            want.push_back(img);
        }
        const auto r = make_renderer(method, lf, {Basis::bilinear, {}}, pool);
        Image out;
        FrameStats stats;
        EXPECT_FALSE(r->collect(out, stats)) << method;
        const std::vector<Camera> cams = mixed_cameras();
        std::size_t next = 0, got = 0;
        while (got < cams.size()) {
            while (next < cams.size() && r->in_flight() < r->max_in_flight()) r->submit(cams[next++]);
            if (r->in_flight() == r->max_in_flight() && next < cams.size()) {
                EXPECT_ANY_THROW(r->submit(cams[next])) << method << ": more than max_in_flight() accepted";
            }
            ASSERT_TRUE(r->collect(out, stats)) << method;
            EXPECT_EQ(out, want[got]) << method << " frame " << got;
            EXPECT_EQ(stats.pixels, std::int64_t(cams[got].width) * cams[got].height) << method;
            ++got;
        }
        EXPECT_EQ(r->in_flight(), 0u) << method;
        EXPECT_FALSE(r->collect(out, stats)) << method;
    }
}

TEST_P(RendererInterface, SequencesWithSizeChangesEqualSingleRenders) {
    const LightField lf = seeded_light_field(4);
    WorkerPool pool(2);
    {
        const std::string method = GetParam();
        const auto r = make_renderer(method, lf, {Basis::cubic, {}}, pool);
        std::vector<Image> frames;
        std::vector<std::size_t> order;
        r->render_sequence(mixed_cameras(), [&](std::size_t n, const Image& image, const FrameStats& s) {
            order.push_back(n);
            frames.push_back(image);
            EXPECT_GT(s.covered, 0) << method;
            EXPECT_LE(s.covered, s.pixels) << method;
        });
        ASSERT_EQ(frames.size(), mixed_cameras().size()) << method;
        const auto fresh = make_renderer(method, lf, {Basis::cubic, {}}, pool);
        for (std::size_t n = 0; n < frames.size(); ++n) {
            EXPECT_EQ(order[n], n) << method;
            Image img;
            fresh->render(mixed_cameras()[n], img);
            EXPECT_EQ(frames[n], img) << method << " frame " << n;
        }
    }
}

TEST(MethodOptions, AreCheckedAgainstEachMethodsDeclaration) {
    const LightField lf = seeded_light_field(5);
    WorkerPool pool(1);
    auto message = [&](const std::string& method, const char* name, double value) {
        RenderOptions o;
        o.method.set(name, value);
        try {
            make_renderer(method, lf, o, pool);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message("rt", "sw-scale", 2).find("method rt has no option 'sw-scale' (its options: windows)"),
              std::string::npos);
    EXPECT_NE(message("sw", "sw-scale", 100).find("sw option sw-scale = 100 is outside"), std::string::npos);
    EXPECT_NE(message("sw", "windows", 0.5).find("windows = 0.5 is neither 0 (off) nor 1 (on)"), std::string::npos);
    EXPECT_EQ(message("sw", "sw-scale", 2), "");
    EXPECT_ANY_THROW(renderer_method("nope"));
    // Every declared default passes its own spec.
    for (const MethodSpec& m : renderer_methods())
        for (const OptionSpec& o : m.options) EXPECT_FALSE(o.problem(o.default_value)) << m.name << " " << o.name;
}

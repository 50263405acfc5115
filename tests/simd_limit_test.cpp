// SPDX-License-Identifier: MIT
// LUMIGRAPH_SIMD caps the kernels' SIMD target: under each compiled target name, rt and sw report the same target,
// never a better one than asked, SCALAR exactly; the capped kernels render the same image within one level; an
// unknown name is refused in one line that lists the known ones.
#include "support/cli_run.h"
#include "support/temp_folder.h"

#include "lumigraph/io/png_file.h"
#include "lumigraph/render/cpu/simd_limit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <regex>
#include <string>

using namespace lumigraph;
using namespace lumigraph::test;

namespace {

/// A small light field for `bench` (its default synthesizes 256 MB, which the sanitizer builds take seconds over).
const std::string& small_light_field() {
    static const TempFolder dir;
    static const std::string path = [] {
        const std::string p = dir.file("small.h5");
        const CliResult r = run_cli("synth --scene plane --st 4x4 --uv 16x16 -o " + p);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        return p;
    }();
    return path;
}

/// The (rt, sw) targets `bench` reports under LUMIGRAPH_SIMD=`name`.
std::pair<std::string, std::string> reported_targets(const std::string& name) {
    const CliResult r = run_cli("bench rt --frames 1 --sizes 8 --threads 1 --light-field " + small_light_field(),
                                "LUMIGRAPH_SIMD=" + name + " ");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::smatch m;
    if (!std::regex_search(r.output, m, std::regex("SIMD target: (\\w+) \\(rt\\), (\\w+) \\(sw\\)"))) {
        ADD_FAILURE() << "no SIMD target in: " << r.output;
        return {};
    }
    return {m[1], m[2]};
}

} // namespace

TEST(SimdLimit, EachTargetNameCapsTheDispatch) {
    LUMIGRAPH_REQUIRE_CLI();
    const std::vector<std::string> compiled = compiled_simd_targets();
    ASSERT_FALSE(compiled.empty());
    EXPECT_EQ(compiled.back(), "SCALAR") << "the fallback every CPU runs";
    std::size_t previous = 0;
    for (std::size_t i = 0; i < compiled.size(); ++i) {
        const auto [rt, sw] = reported_targets(compiled[i]);
        EXPECT_EQ(rt, sw) << compiled[i];
        const auto at = std::find(compiled.begin(), compiled.end(), rt);
        ASSERT_NE(at, compiled.end()) << rt;
        const std::size_t index = std::size_t(at - compiled.begin());
        EXPECT_GE(index, i) << "asked for at most " << compiled[i] << ", got " << rt;
        EXPECT_GE(index, previous) << "a lower cap chose a better target";
        previous = index;
    }
    EXPECT_EQ(reported_targets("scalar").first, "SCALAR") << "names are case-insensitive";
}

TEST(SimdLimit, EveryTargetRendersTheSameImage) {
    LUMIGRAPH_REQUIRE_CLI();
    const TempFolder dir;
    ASSERT_EQ(run_cli("synth --scene fruit --st 6x6 --uv 32x32 -o " + dir.file("lf.h5")).exit_code, 0);
    for (const char* method : {"rt", "sw"}) {
        Image best;
        for (const std::string& target : compiled_simd_targets()) {
            const std::string out = dir.file(std::string(method) + "_" + target + ".png");
            const CliResult r = run_cli("render " + dir.file("lf.h5") + " --method " + method +
                                            " --basis cubic --eye 0.3,-0.2,3 --look-at 0,0,0 --up 0.2,1,0 --size "
                                            "61x47 -o " +
                                            out,
                                        "LUMIGRAPH_SIMD=" + target + " ");
            ASSERT_EQ(r.exit_code, 0) << target << ": " << r.output;
            const Image image = read_png(out);
            if (best.empty()) {
                best = image;
                continue;
            }
            int worst = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const Rgba8 a = image.at(x, y), b = best.at(x, y);
                    worst = std::max(
                        {worst, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
                }
            EXPECT_LE(worst, 1) << method << " under " << target << " against " << compiled_simd_targets().front();
        }
    }
}

TEST(SimdLimit, AnUnknownNameIsRefusedInOneLine) {
    LUMIGRAPH_REQUIRE_CLI();
    const CliResult r =
        run_cli("bench rt --frames 1 --sizes 8 --light-field " + small_light_field(), "LUMIGRAPH_SIMD=NEON ");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find("LUMIGRAPH_SIMD=NEON: not a SIMD target this build has (it has "), std::string::npos)
        << r.output;
}

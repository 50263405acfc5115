// SPDX-License-Identifier: MIT
// `lumigraph bench --json`: every measurement names the commit, the machine, the SIMD target and its threads;
// `bench gl --light-field`: one row per texture filter x pipes x tiles on a real container, camera or path.
#include "support/cli_run.h"
#include "support/gl.h"
#include "support/temp_folder.h"

#include "lumigraph/analysis/frame_benchmark.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/render/cpu/sw_frame.h"

#include <nlohmann/json.hpp>

#include <string>

using namespace lumigraph;
using namespace lumigraph::test;

TEST(BenchCommand, JsonRecordsCommitMachineSimdTargetAndThreads) {
    LUMIGRAPH_REQUIRE_CLI();
    TempFolder folder;
    const std::string lf = (folder.path() / "plane.h5").string();
    CliResult r = run_cli("synth --scene plane --st 4x4 --uv 16x16 -o " + lf);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run_cli(
        "bench table1 --json --frames 1 --sizes 32 --threads 2 --benchmark-views benchmark,rolled --light-field " + lf,
        "", " 2>/dev/null");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);
    ASSERT_EQ(j.size(), 8u); // rt and sw, 1 and 2 threads, two views
    for (const auto& m : j) {
        EXPECT_TRUE(m.at("view") == "benchmark" || m.at("view") == "rolled") << m.dump();
        EXPECT_FALSE(m.at("cpus_allowed").empty());
        EXPECT_EQ(m.at("threads_pinned"), false);
        EXPECT_FALSE(m.at("commit").get<std::string>().empty());
        EXPECT_FALSE(m.at("machine").get<std::string>().empty());
        EXPECT_GE(m.at("hardware_threads").get<int>(), 1);
        const std::string method = m.at("method");
        EXPECT_EQ(m.at("simd_target").get<std::string>(),
                  method == "rt" ? detail::rt_simd_target() : detail::sw_simd_target());
        EXPECT_TRUE(m.at("threads") == 1 || m.at("threads") == 2);
    }
}

// Each view bench measures is covered in every pixel by the benchmark slab, so their rates compare like for like.
TEST(BenchCommand, EveryBenchmarkViewIsCoveredEverywhere) {
    const SlabGeometry g = benchmark_slab_geometry(4, 4, 8, 8);
    const LightField lf({Slab::allocate(g)});
    WorkerPool pool(1);
    RtRenderer rt(lf, {Basis::bilinear, {}}, pool);
    const std::vector<BenchmarkView> views = benchmark_views(96, 96);
    ASSERT_EQ(views.size(), 3u);
    for (const BenchmarkView& v : views) {
        Image image;
        const FrameStats s = rt.render(v.camera, image);
        EXPECT_EQ(s.covered, s.pixels) << v.name;
    }
}

TEST(BenchCommand, GlOnALightFieldPrintsOneRowPerFilterPipesAndTiles) {
    LUMIGRAPH_REQUIRE_CLI();
    LUMIGRAPH_SKIP_WITHOUT_GL();
    TempFolder folder;
    const std::string lf = (folder.path() / "plane.h5").string();
    const std::string path = (folder.path() / "wobble.json").string();
    CliResult r = run_cli("synth --scene plane --st 4x4 --uv 16x16 -o " + lf);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run_cli("path wobble --frames 3 --size 24x24 --light-field " + lf + " -o " + path);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run_cli("bench gl --light-field " + lf + " --path " + path +
                " --pipes 1,2 --tiles 1,2 --texture-filter 0,1 --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* filter : {"0", "1"})
        for (const char* row : {"     1      1 ", "     1      2 ", "     2      1 ", "     2      2 "}) {
            const std::string line = std::string("\n     ") + filter + " " + row;
            EXPECT_NE(r.output.find(line), std::string::npos) << line << " in " << r.output;
        }
    EXPECT_NE(r.output.find("frames are not encoded"), std::string::npos) << r.output;
    // A camera and a path together, or neither, is refused with one line.
    r = run_cli("bench gl --light-field " + lf + " --pipes 1");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("needs --path FILE or --camera FILE"), std::string::npos) << r.output;
}

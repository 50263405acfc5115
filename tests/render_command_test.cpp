// SPDX-License-Identifier: MIT
// `lumigraph render` and `lumigraph path`: a sequence equals single renders, the output equals the library's
// render, bad input fails with one line naming what is wrong, and a failed render leaves an existing output
// untouched.
#include "support/cli_run.h"
#include "support/temp_folder.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/render/cpu/rt_renderer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

using namespace lumigraph;
using namespace lumigraph::test;
namespace fs = std::filesystem;

namespace {

struct Fixture {
    TempFolder folder;
    fs::path dir = folder.path();
    fs::path lf = dir / "fruit.h5";
    Fixture() {
        const CliResult r = run_cli("synth --scene fruit --st 6x6 --uv 32x32 -o " + lf.string());
        EXPECT_EQ(r.exit_code, 0) << r.output;
    }
};

} // namespace

TEST(RenderCommand, SequenceEqualsSingleRendersAndTheLibrary) {
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    const fs::path path = f.dir / "wobble.json";
    CliResult r =
        run_cli("path wobble --frames 3 --size 48x40 --light-field " + f.lf.string() + " -o " + path.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run_cli("render " + f.lf.string() + " --basis cubic --threads 2 --path " + path.string() + " -o " +
                (f.dir / "seq").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("frames/s"), std::string::npos) << r.output;

    const std::vector<Camera> cameras = read_camera_path_file(path.string());
    const LightField lf = read_light_field(f.lf.string());
    WorkerPool pool(1);
    RtRenderer renderer(lf, {Basis::cubic, {}}, pool);
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        const fs::path cam = f.dir / ("cam" + std::to_string(i) + ".json");
        write_text_atomically(cam.string(), camera_to_json(cameras[i]).dump());
        const fs::path single = f.dir / ("single" + std::to_string(i) + ".png");
        r = run_cli("render " + f.lf.string() + " --basis cubic --threads 1 --camera " + cam.string() + " -o " +
                    single.string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04zu.png", i);
        // The same pixels (a path's frames are encoded with the fast PNG setting, so the bytes differ).
        EXPECT_EQ(read_png(single.string()), read_png((f.dir / "seq" / name).string())) << name;
        Image expected;
        renderer.render(cameras[i], expected);
        EXPECT_EQ(read_png(single.string()), expected);
    }
}

// With --stats and no -o, a path's frames are rendered and timed but never encoded: no file besides the statistics,
// whose per-frame figures are those of the rendered path.
TEST(RenderCommand, StatsAloneTimesFramesWithoutWritingThem) {
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    const fs::path path = f.dir / "wobble.json";
    CliResult r =
        run_cli("path wobble --frames 3 --size 40x32 --light-field " + f.lf.string() + " -o " + path.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto files_before = std::distance(fs::directory_iterator(f.dir), fs::directory_iterator());
    const fs::path stats = f.dir / "stats.json";
    r = run_cli("render " + f.lf.string() + " --path " + path.string() + " --stats " + stats.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(std::distance(fs::directory_iterator(f.dir), fs::directory_iterator()), files_before + 1);
    const nlohmann::json j = nlohmann::json::parse(read_bytes(stats));
    const std::vector<Camera> cameras = read_camera_path_file(path.string());
    ASSERT_EQ(j.at("frames").size(), cameras.size()) << j.dump();
    const LightField lf = read_light_field(f.lf.string());
    WorkerPool pool(1);
    RtRenderer renderer(lf, {Basis::bilinear, {}}, pool);
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        Image image;
        const FrameStats expected = renderer.render(cameras[i], image);
        EXPECT_EQ(j["frames"][i].at("covered").get<std::int64_t>(), expected.covered) << i;
        EXPECT_EQ(j["frames"][i].at("pixels").get<std::int64_t>(), expected.pixels) << i;
    }
    // Neither an output nor statistics: nothing would come of the render.
    r = run_cli("render " + f.lf.string() + " --path " + path.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("needs -o"), std::string::npos) << r.output;
}

TEST(RenderCommand, BadInputGetsOneLineAndLeavesTheOutputAlone) {
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    const fs::path out = f.dir / "keep.png";
    write_text_atomically(out.string(), "precious");
    const std::string cam = " --eye 0,0,3 --look-at 0,0,0 --size 32x32 -o " + out.string();
    const struct {
        std::string args, expected;
    } cases[] = {
        {"render " + (f.dir / "missing.h5").string() + cam, "missing.h5"},
        {"render " + f.lf.string() + " --basis quadratic" + cam, "--basis 'quadratic'"},
        {"render " + f.lf.string() + " --method xx" + cam, "--method 'xx'"},
        {"render " + f.lf.string() + " --threads -3" + cam, "--threads -3"},
        {"render " + f.lf.string() + " --eye 0,0,3 --look-at 0,0,0 --size 0x32 -o " + out.string(), "--size 0x32"},
        {"render " + f.lf.string() + " --eye 0,0 --look-at 0,0,0 --size 32x32 -o " + out.string(), "--eye '0,0'"},
        {"render " + f.lf.string() + " --fov 180" + cam, "--fov 180"},
        {"render " + f.lf.string() + " --path " + (f.dir / "nope.json").string() + " -o " + f.dir.string(),
         "nope.json"},
    };
    for (const auto& c : cases) {
        const CliResult r = run_cli(c.args);
        EXPECT_EQ(r.exit_code, 1) << c.args << ": " << r.output;
        EXPECT_EQ(r.output.rfind("lumigraph: ", 0), 0u) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
        EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << ": " << r.output;
        EXPECT_EQ(read_bytes(out), "precious");
    }
}

TEST(PathCommand, RefusesUnknownKindsAndAbsurdCounts) {
    LUMIGRAPH_REQUIRE_CLI();
    CliResult r = run_cli("path spiral -o /tmp/lumigraph_never.json");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("spiral"), std::string::npos) << r.output;
    r = run_cli("path orbit --frames 0 -o /tmp/lumigraph_never.json");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("--frames 0"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists("/tmp/lumigraph_never.json"));
}

// SPDX-License-Identifier: MIT
// `lumigraph view` in a real window: run under Xvfb (scripts/with-xvfb.sh, as CTest starts it), where Mesa's
// llvmpipe draws. Replayed frames equal `render --path` (rt, sw bit for bit; gl within one level), the panel's readout
// agrees with `--stats`, synthetic input through the X server (xdotool) moves the camera and switches the basis, and
// without a display the command says so in one line.
#include "support/cli_run.h"
#include "support/gl.h"
#include "support/image_compare.h"
#include "support/temp_folder.h"

#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/json_file.h"
#include "lumigraph/io/png_file.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace lumigraph;
using namespace lumigraph::test;
namespace fs = std::filesystem;

namespace {

bool have_display() {
    const char* d = std::getenv("DISPLAY");
    return d && *d;
}

#define SKIP_WITHOUT_DISPLAY()                                                                                         \
    do {                                                                                                               \
        if (!have_display()) GTEST_SKIP() << "no DISPLAY: run through scripts/with-xvfb.sh (ctest does)";              \
    } while (0)

nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

struct Fixture {
    TempFolder folder;
    std::string lf = folder.file("fruit.h5");
    std::string path = folder.file("wobble.json");
    /// `depth`: the light field with its ray-traced depth maps.
    explicit Fixture(bool depth = false) {
        CliResult r =
            run_cli("synth --scene fruit --st 6x6 --uv 32x32 " + std::string(depth ? "--depth " : "") + "-o " + lf);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        r = run_cli("path wobble --frames 3 --size 64x48 --light-field " + lf + " -o " + path);
        EXPECT_EQ(r.exit_code, 0) << r.output;
    }
};

/// Replays the path in the window and through `render --path` with `method` and `flags`; returns the largest
/// channel difference over all frames, and checks the readout against the stats on the way.
int replay_against_render(const std::string& method, const std::string& flags, bool depth = false) {
    Fixture f(depth);
    const std::string common = " --method " + method + " --basis bilinear --threads 2 " + flags;
    CliResult r = run_cli("render " + f.lf + common + " --path " + f.path + " -o " + f.folder.file("render") +
                          " --stats " + f.folder.file("render.json"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = run_cli("view " + f.lf + common + " --replay " + f.path + " --screenshot-dir " + f.folder.file("view") +
                    " --stats " + f.folder.file("view.json"),
                "timeout 60 ");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    int worst = 0;
    const std::vector<Camera> cameras = read_camera_path_file(f.path);
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04zu.png", i);
        const Image rendered = read_png((fs::path(f.folder.file("render")) / name).string());
        const Image shown = read_png((fs::path(f.folder.file("view")) / name).string());
        EXPECT_EQ(shown.width(), cameras[i].width);
        EXPECT_EQ(shown.height(), cameras[i].height);
        if (shown.width() != rendered.width() || shown.height() != rendered.height()) return 256;
        worst = std::max(worst, max_channel_difference(shown, rendered));
    }

    // The stats of the frames shown are render's (times aside), and the readout is the last frame's.
    const nlohmann::json rs = read_json(f.folder.file("render.json"));
    const nlohmann::json vs = read_json(f.folder.file("view.json"));
    EXPECT_EQ(vs["frames"].size(), cameras.size());
    for (std::size_t i = 0; i < std::min(vs["frames"].size(), rs["frames"].size()); ++i)
        for (const auto& [key, value] : rs["frames"][i].items()) {
            const bool time = key == "ms" || key.ends_with("_ms");
            if (!time) {
                EXPECT_EQ(vs["frames"][i][key], value) << method << " frame " << i << " " << key;
            }
        }
    const nlohmann::json& readout = vs["readout"];
    EXPECT_EQ(readout["method"], method);
    EXPECT_EQ(readout["basis"], "bilinear");
    EXPECT_EQ(readout["depth"], depth ? "stored" : "plane");
    EXPECT_EQ(readout["threads"], 2);
    EXPECT_EQ(readout["width"], cameras.back().width);
    EXPECT_EQ(readout["divisor"], 1);
    const Vec3& eye = cameras.back().eye;
    EXPECT_EQ(readout["eye"], nlohmann::json({eye.x, eye.y, eye.z}));
    const nlohmann::json& last = vs["frames"].back();
    for (const auto& [key, value] : readout["counters"].items()) EXPECT_EQ(last[key], value) << key;
    // Median and worst are frame times the stats hold.
    bool median_found = false, worst_found = false;
    for (const auto& frame : vs["frames"]) {
        median_found |= frame["ms"] == readout["median_ms"];
        worst_found |= frame["ms"] == readout["worst_ms"];
    }
    EXPECT_TRUE(median_found) << readout.dump();
    EXPECT_TRUE(worst_found) << readout.dump();
    return worst;
}

} // namespace

TEST(Viewer, WithoutADisplaySaysSoInOneLine) {
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    const CliResult r = run_cli("view " + f.lf, "env -u DISPLAY -u WAYLAND_DISPLAY ");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find("display"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("`lumigraph render` works without one"), std::string::npos) << r.output;
    // A display that cannot be reached is the same line.
    const CliResult unreachable = run_cli("view " + f.lf, "env DISPLAY=:999 ");
    EXPECT_EQ(unreachable.exit_code, 1) << unreachable.output;
    EXPECT_EQ(std::count(unreachable.output.begin(), unreachable.output.end(), '\n'), 1) << unreachable.output;
    EXPECT_NE(unreachable.output.find("render"), std::string::npos) << unreachable.output;
}

TEST(Viewer, ReplayEqualsRenderPathRt) {
    LUMIGRAPH_REQUIRE_CLI();
    SKIP_WITHOUT_DISPLAY();
    EXPECT_EQ(replay_against_render("rt", ""), 0);
}

TEST(Viewer, ReplayEqualsRenderPathSw) {
    LUMIGRAPH_REQUIRE_CLI();
    SKIP_WITHOUT_DISPLAY();
    EXPECT_EQ(replay_against_render("sw", ""), 0);
}

TEST(Viewer, ReplayMatchesRenderPathGl) {
    LUMIGRAPH_REQUIRE_CLI();
    SKIP_WITHOUT_DISPLAY();
    LUMIGRAPH_SKIP_WITHOUT_GL();
    EXPECT_LE(replay_against_render("gl", "--pipes 2 --tiles 2"), 1);
}

TEST(Viewer, ReplayWithDepthMapsEqualsRenderPath) {
    LUMIGRAPH_REQUIRE_CLI();
    SKIP_WITHOUT_DISPLAY();
    EXPECT_EQ(replay_against_render("rt", "--depth stored", true), 0);
    EXPECT_LE(replay_against_render("gl", "--depth stored", true), 1);
}

TEST(Viewer, SyntheticInputMovesTheCameraAndSwitchesTheBasis) {
    LUMIGRAPH_REQUIRE_CLI();
    SKIP_WITHOUT_DISPLAY();
    if (std::system("command -v xdotool >/dev/null") != 0) GTEST_SKIP() << "xdotool is not installed";
    Fixture f(true);
    const std::string stats = f.folder.file("input.json");
    // The viewer in the background; xdotool waits for its window, then drags, presses 1 (constant) and Esc.
    const std::string script =
        "( timeout 60 '" + std::string(LUMIGRAPH_CLI) + "' view " + f.lf +
        " --size 160x120 --threads 1 --no-panel --output-folder " + f.folder.string() + " --stats " + stats +
        " & viewer=$!; " + "w=$(timeout 30 xdotool search --sync --name 'lumigraph view' | head -n 1); " +
        "xdotool mousemove --window $w 80 60 sleep 0.2 key p mousedown 1 mousemove --window $w 100 70 "
        "mousemove --window $w 120 80 mouseup 1 sleep 0.2 key p key 1 sleep 0.3 key shift+s sleep 0.2 "
        "key bracketleft key bracketleft key period key period key period sleep 0.2 key z sleep 0.3 key Escape; "
        "wait $viewer )";
    ASSERT_EQ(std::system(script.c_str()), 0) << script;
    const nlohmann::json s = read_json(stats);
    const nlohmann::json& view = s["view"];
    EXPECT_EQ(view["basis"], "constant") << view.dump();
    EXPECT_EQ(view["depth"], "stored") << view.dump(); // Z: the depth maps on, and a frame with them shown
    EXPECT_EQ(s["readout"]["depth"], "stored") << s["readout"].dump();
    // [ [ moved the focal plane two steps of st_z / 20 towards -z; . . . widened the aperture 0 -> 1 -> 1.5 -> 2.
    EXPECT_DOUBLE_EQ(view["focal_plane_z"].get<double>(), -0.1) << view.dump(); // the benchmark slab: st_z = 1
    EXPECT_EQ(view["aperture"], 2.0) << view.dump();
    EXPECT_EQ(s["shown"].front()["basis"], "bilinear");
    // The drag orbited the eye around the look-at point: the eye moved, its distance to the look-at point did not.
    const Vec3 eye0{view["home_eye"][0], view["home_eye"][1], view["home_eye"][2]};
    const Vec3 eye1{view["eye"][0], view["eye"][1], view["eye"][2]};
    const Vec3 at{view["look_at"][0], view["look_at"][1], view["look_at"][2]};
    EXPECT_GT(length(eye1 - eye0), 1e-3) << view.dump();
    EXPECT_NEAR(length(eye1 - at), length(eye0 - at), 1e-9 * length(eye0 - at));

    // P ... P wrote the path of the drag, which `render --path` replays; Shift+S wrote the frame shown.
    std::vector<fs::path> paths, shots;
    for (const auto& entry : fs::directory_iterator(f.folder.path())) {
        const std::string name = entry.path().filename().string();
        if (name.starts_with("path-")) paths.push_back(entry.path());
        if (name.starts_with("lumigraph-")) shots.push_back(entry.path());
    }
    ASSERT_EQ(paths.size(), 1u);
    const std::vector<Camera> recorded = read_camera_path_file(paths[0].string());
    ASSERT_GE(recorded.size(), 1u);
    EXPECT_EQ(recorded.back().eye, eye1);
    EXPECT_EQ(recorded.back().width, 160);
    const CliResult r = run_cli("render " + f.lf + " --path " + paths[0].string() + " -o " + f.folder.file("rec"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    ASSERT_EQ(shots.size(), 1u);
    // The frame shown then: full size, or reduced (1/2, 1/4, ...) if the refinement was not yet on screen.
    const Image shot = read_png(shots[0].string());
    EXPECT_EQ(160 % shot.width(), 0) << shot.width();
    EXPECT_EQ(shot.width() * 120, shot.height() * 160);
}

TEST(Viewer, BadOptionsGetOneLineNamingTheOption) {
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    const std::pair<std::string, std::string> cases[] = {
        {"--method nope", "--method"},
        {"--size 0x0", "--size"},
        {"--screenshot-dir " + f.folder.file("shots"), "--screenshot-dir"},
        {"--window-shot " + f.folder.file("w.png"), "--window-shot"},
        {"--pipes 0 --method gl", "--pipes"},
    };
    for (const auto& [args, named] : cases) {
        const CliResult r = run_cli("view " + f.lf + " " + args);
        EXPECT_EQ(r.exit_code, 1) << args << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << ": " << r.output;
        EXPECT_NE(r.output.find(named), std::string::npos) << args << ": " << r.output;
    }
    if (!have_display()) return;
    const CliResult missing = run_cli("view " + f.lf + " --replay " + f.folder.file("none.json"), "timeout 60 ");
    EXPECT_EQ(missing.exit_code, 1) << missing.output;
    EXPECT_NE(missing.output.find("none.json"), std::string::npos) << missing.output;
    const CliResult no_depth = run_cli("view " + f.lf + " --depth stored", "timeout 60 ");
    EXPECT_EQ(no_depth.exit_code, 1) << no_depth.output;
    EXPECT_NE(no_depth.output.find("has no depth maps"), std::string::npos) << no_depth.output;
}

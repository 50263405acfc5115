// SPDX-License-Identifier: MIT
// The bad_input section: every refused input the CLI knows of, each with its exit code (1) and the one line
// on stderr that names the file or option and what is wrong. Nothing is written for a refused command.
#include "support/cli_run.h"
#include "support/temp_folder.h"

#include "lumigraph/core/atomic_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

using namespace lumigraph;
using namespace lumigraph::test;
namespace fs = std::filesystem;

namespace {

struct BadInput {
    std::string args;     ///< after `lumigraph`; {dir} is replaced by the test's folder
    std::string expected; ///< must appear in the message
};

std::string expand(std::string s, const std::string& dir) {
    for (std::size_t at; (at = s.find("{dir}")) != std::string::npos;) s.replace(at, 5, dir);
    return s;
}

} // namespace

TEST(BadInput, EveryRefusedInputGetsExitOneAndOneLineNamingTheProblem) {
    LUMIGRAPH_REQUIRE_CLI();
    const TempFolder folder;
    const fs::path& dir = folder.path();
    const std::string d = dir.string();
    // A valid small light field, and damaged copies of it.
    ASSERT_EQ(run_cli("synth --scene plane --st 4x4 --uv 16x16 -o " + d + "/good.h5").exit_code, 0);
    ASSERT_EQ(run_cli("compress " + d + "/good.h5 --codec bc1 -o " + d + "/bc1.h5").exit_code, 0);
    {
        const std::string bytes = read_bytes(d + "/good.h5");
        write_text_atomically(d + "/truncated.h5", bytes.substr(0, bytes.size() / 2));
        write_text_atomically(d + "/short_by_one.h5", bytes.substr(0, bytes.size() - 1));
    }
    write_text_atomically(d + "/garbage.h5", std::string(4096, '\x5a'));
    write_text_atomically(d + "/empty.h5", "");
    write_text_atomically(d + "/not_json.json", "{eye: oops");
    write_text_atomically(d + "/fov0.json", R"({"eye":[0,0,3],"look_at":[0,0,0],"fov_deg":0,"width":8,"height":8})");
    write_text_atomically(d + "/fov180.json",
                          R"({"eye":[0,0,3],"look_at":[0,0,0],"fov_deg":180,"width":8,"height":8})");
    write_text_atomically(d + "/zero_size.json",
                          R"({"eye":[0,0,3],"look_at":[0,0,0],"fov_deg":30,"width":0,"height":0})");
    write_text_atomically(d + "/infinite.json",
                          R"({"eye":[0,0,1e999],"look_at":[0,0,0],"fov_deg":30,"width":8,"height":8})");
    write_text_atomically(d + "/no_eye.json", R"({"look_at":[0,0,0],"fov_deg":30,"width":8,"height":8})");
    write_text_atomically(d + "/empty_path.json", "[]");
    write_text_atomically(d + "/path_not_list.json", R"({"frames":1})");
    write_text_atomically(d + "/not_png.png", "not an image at all");

    const std::string cam = " --eye 0,0,3 --look-at 0,0,0 --size 16x16 -o {dir}/out.png";
    const BadInput cases[] = {
        // Containers
        {"info {dir}/missing.h5", "missing.h5"},
        {"info {dir}", "folder"},
        {"info {dir}/garbage.h5", "garbage.h5"},
        {"info {dir}/empty.h5", "empty.h5"},
        {"render {dir}/truncated.h5" + cam, "truncated.h5"},
        {"render {dir}/short_by_one.h5" + cam, "short_by_one.h5"},
        // Cameras and paths
        {"render {dir}/good.h5 --camera {dir}/not_json.json -o {dir}/out.png", "not valid JSON"},
        {"render {dir}/good.h5 --camera {dir}/fov0.json -o {dir}/out.png", "fov_deg"},
        {"render {dir}/good.h5 --camera {dir}/fov180.json -o {dir}/out.png", "fov_deg"},
        {"render {dir}/good.h5 --camera {dir}/zero_size.json -o {dir}/out.png", "width"},
        {"render {dir}/good.h5 --camera {dir}/infinite.json -o {dir}/out.png", "not valid JSON"}, // 1e999 overflows
        {"render {dir}/good.h5 --camera {dir}/no_eye.json -o {dir}/out.png", "'eye' is missing"},
        {"render {dir}/good.h5 --path {dir}/empty_path.json -o {dir}/frames", "empty"},
        {"render {dir}/good.h5 --path {dir}/path_not_list.json -o {dir}/frames", "list of cameras"},
        {"render {dir}/good.h5 --eye 0,0,3 --look-at 0,0,0 --size 0x0 -o {dir}/out.png", "--size 0x0"},
        {"render {dir}/good.h5 --eye 0,0,3 --look-at 0,0,0 --size 99999x8 -o {dir}/out.png", "--size 99999x8"},
        {"render {dir}/good.h5 --eye 0,0,3 --look-at 0,0,3 --size 8x8 -o {dir}/out.png", "coincide"},
        {"render {dir}/good.h5 --eye nan,0,3 --look-at 0,0,0 --size 8x8 -o {dir}/out.png", "--eye 'nan,0,3'"},
        {"render {dir}/good.h5 --fov 0" + cam, "--fov 0"},
        // Options
        {"render {dir}/good.h5 --method xyz" + cam, "--method 'xyz'"},
        {"render {dir}/good.h5 --basis quartic" + cam, "--basis 'quartic'"},
        {"render {dir}/good.h5 --threads 5000" + cam, "--threads 5000"},
        {"render {dir}/good.h5 --method gl --pipes 0" + cam, "--pipes 0 is outside [1, 64]"},
        {"render {dir}/good.h5 --method sw --sw-scale 100" + cam, "--sw-scale 100"},
        {"render {dir}/good.h5 --method gl --tiles 2.5" + cam, "--tiles 2.5 is not an integer"},
        {"render {dir}/good.h5 --method rt --pipes 2" + cam, "--pipes is an option of method gl, not of rt"},
        {"render {dir}/good.h5 --method rt --sw-scale 2" + cam, "--sw-scale is an option of method sw, not of rt"},
        {"render {dir}/good.h5 --method rt --dump-intermediate {dir}/i.png" + cam, "--dump-intermediate"},
        {"render {dir}/good.h5 --depth-vote 9" + cam,
         "--depth-vote 9: the depth vote's radius must be 1 .. 8 node spacings, or 0"},
        {"render {dir}/bc1.h5 --depth-vote 9" + cam, "--depth-vote 9"}, // compressed: the decoded-tile path
        {"render {dir}/good.h5 --method sw --depth-vote -1" + cam, "--depth-vote -1"},
        {"evaluate {dir}/good.h5 --depth estimate --depth-vote 9", "--depth-vote 9"},
        {"view {dir}/good.h5 --depth-vote 99", "--depth-vote 99"}, // before any window opens
        {"synth --scene fruit --slabs 7 -o {dir}/x.h5", "--slabs 7"},
        {"synth --scene fruit --slabs 0 -o {dir}/x.h5", "--slabs 0"},
        {"synth --scene fruit --st 1x1 -o {dir}/x.h5", "--st 1x1"},
        {"synth --scene fruit --uv 0x0 -o {dir}/x.h5", "--uv 0x0"},
        {"synth --scene fruit --st 4096x4096 --uv 16384x16384 -o {dir}/x.h5", "memory"},
        {"synth --scene teapot -o {dir}/x.h5", "teapot"},
        {"synth --scene fruit -o {dir}/no_such_folder/x.h5", "no_such_folder"},
        {"path orbit --frames 0 -o {dir}/p.json", "--frames 0"},
        {"path orbit --fov 180 -o {dir}/p.json", "--fov 180"},
        {"path orbit --size 0x5 -o {dir}/p.json", "--size 0x5"},
        {"path orbit --size 5 -o {dir}/p.json", "--size '5'"},
        {"bench rt --frames 0", "--frames 0"},
        {"bench nothing", "nothing"},
        // Images
        {"compare {dir}/not_png.png {dir}/not_png.png", "not_png.png"},
        {"compare {dir}/missing.png {dir}/not_png.png", "missing.png"},
        {"montage {dir}/not_png.png -o {dir}/sheet.png", "not_png.png"},
    };
    for (const BadInput& c : cases) {
        const std::string args = expand(c.args, d);
        const CliResult r = run_cli(args);
        EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
        EXPECT_EQ(r.output.rfind("lumigraph: ", 0), 0u) << args << "\n" << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(expand(c.expected, d)), std::string::npos) << args << "\n" << r.output;
    }
    // Nothing was written by any refused command.
    for (const char* name : {"out.png", "x.h5", "p.json", "sheet.png", "frames"})
        EXPECT_FALSE(fs::exists(dir / name)) << name;
}

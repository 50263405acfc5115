// SPDX-License-Identifier: MIT
// `lumigraph synth`: a small run writes a container; bad values fail with one line naming the option and
// value.
#include "support/cli_run.h"
#include "support/temp_folder.h"

#include <filesystem>

using namespace lumigraph::test;

TEST(SynthCommand, WritesAContainerAndReportsTheRate) {
    LUMIGRAPH_REQUIRE_CLI();
    const TempFolder f;
    const auto path = f / "synth_command_test.lf";
    const CliResult r = run_cli("synth --scene fruit --st 4x4 --uv 16x16 --slabs 2 --threads 2 -o " + path.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("Mrays/s"), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::exists(path));
}

TEST(SynthCommand, BadValuesNameTheOptionAndValue) {
    LUMIGRAPH_REQUIRE_CLI();
    const struct {
        const char* args;
        const char* expected;
    } cases[] = {
        {"--scene fruit --st 1x1", "--st 1x1"},   {"--scene fruit --uv 0x5", "--uv 0x5"},
        {"--scene fruit --slabs 7", "--slabs 7"}, {"--scene teapot", "teapot"},
        {"--scene fruit --st 32", "--st '32'"},   {"--scene fruit --uv 2x2x2", "--uv '2x2x2'"},
    };
    for (const auto& c : cases) {
        const CliResult r = run_cli(std::string("synth ") + c.args + " -o /tmp/lumigraph_never_written.lf");
        EXPECT_EQ(r.exit_code, 1) << c.args << ": " << r.output;
        EXPECT_EQ(r.output.rfind("lumigraph: ", 0), 0u) << r.output;
        EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    }
    const CliResult r = run_cli("synth --scene teapot -o /tmp/lumigraph_never_written.lf");
    for (const char* name : {"fruit", "plane", "depth"}) EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
}

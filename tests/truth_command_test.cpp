// SPDX-License-Identifier: MIT
// `lumigraph truth`: writes the ground-truth PNG of the camera's size; missing camera or scene is an error.
#include "support/cli_run.h"
#include "support/temp_folder.h"

#include "lumigraph/io/png_file.h"

#include <filesystem>

using namespace lumigraph::test;

TEST(TruthCommand, WritesAPngOfTheCameraSize) {
    LUMIGRAPH_REQUIRE_CLI();
    const TempFolder f;
    const auto path = f / "truth_command_test.png";
    const CliResult r = run_cli("truth --scene fruit --eye 0,0,3.08 --look-at 0,0,0 --size 40x30 -o " + path.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const lumigraph::Image image = lumigraph::read_png(path.string());
    EXPECT_EQ(image.width(), 40);
    EXPECT_EQ(image.height(), 30);
    EXPECT_EQ(image.at(20, 15).a, 255);
}

TEST(TruthCommand, MissingCameraOrUnknownSceneFails) {
    LUMIGRAPH_REQUIRE_CLI();
    CliResult r = run_cli("truth --scene fruit -o /tmp/lumigraph_never_written.png");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("--camera"), std::string::npos) << r.output;
    r = run_cli("truth --scene nope --eye 0,0,3 --look-at 0,0,0 --size 8x8 -o /tmp/lumigraph_never_written.png");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("--scene"), std::string::npos) << r.output;
}

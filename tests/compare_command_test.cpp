// SPDX-License-Identifier: MIT
// `lumigraph compare`: text and JSON output, "inf" for identical images, errors naming the files.
#include "support/cli_run.h"
#include "support/temp_folder.h"

#include "lumigraph/io/png_file.h"

#include <filesystem>
#include <nlohmann/json.hpp>

using namespace lumigraph::test;

namespace {

std::string write_test_image(const std::string& path, std::uint8_t red) {
    lumigraph::Image image(16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) image.at(x, y) = {red, std::uint8_t(x * 16), std::uint8_t(y * 16), 255};
    lumigraph::write_png(path, image);
    return path;
}

} // namespace

TEST(CompareCommand, PrintsPsnrAndSsim) {
    LUMIGRAPH_REQUIRE_CLI();
    const TempFolder f;
    const std::string a = write_test_image(f.file("a.png"), 100);
    const std::string b = write_test_image(f.file("b.png"), 110); // red off by 10: PSNR 32.902 dB
    CliResult r = run_cli("compare " + a + " " + b);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("PSNR 32.902 dB"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("SSIM"), std::string::npos) << r.output;
    r = run_cli("compare " + a + " " + b + " --json");
    EXPECT_EQ(r.output.rfind("{\"psnr\":32.902", 0), 0u) << r.output;
    r = run_cli("compare " + a + " " + a + " --json");
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j.at("psnr"), "inf");
    EXPECT_EQ(j.at("ssim").get<double>(), 1.0);
}

TEST(CompareCommand, FoldersCompareSameNamedImagesAndReportTheMean) {
    LUMIGRAPH_REQUIRE_CLI();
    namespace fs = std::filesystem;
    const TempFolder f;
    const fs::path dir_a = f / "dir_a", dir_b = f / "dir_b";
    fs::create_directories(dir_a);
    fs::create_directories(dir_b);
    for (const char* name : {"frame_0000.png", "frame_0001.png"}) {
        write_test_image((dir_a / name).string(), 100);
        write_test_image((dir_b / name).string(), 110);
    }
    CliResult r = run_cli("compare " + dir_a.string() + " " + dir_b.string() + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_NEAR(j.at("mean_psnr").get<double>(), 32.902, 1e-3);
    EXPECT_EQ(j.at("frames").size(), 2u);
    fs::remove(dir_b / "frame_0001.png");
    r = run_cli("compare " + dir_a.string() + " " + dir_b.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("frame_0001.png"), std::string::npos) << r.output;
}

TEST(CompareCommand, MissingFileIsNamed) {
    LUMIGRAPH_REQUIRE_CLI();
    const TempFolder f;
    const std::string a = write_test_image(f.file("c.png"), 1), missing = f.file("no_such_image.png");
    const CliResult r = run_cli("compare " + a + " " + missing);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
}

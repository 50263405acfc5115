// SPDX-License-Identifier: MIT
// `lumigraph compare`: text and JSON output, "inf" for identical images, errors naming the files.
#include "cli_run.h"

#include "lumigraph/io/png_file.h"

#include <filesystem>

using namespace lumigraph::test;

namespace {

std::string write_test_image(const char* name, std::uint8_t red) {
    lumigraph::Image image(16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) image.at(x, y) = {red, std::uint8_t(x * 16), std::uint8_t(y * 16), 255};
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    lumigraph::write_png(path, image);
    return path;
}

} // namespace

TEST(CompareCommand, PrintsPsnrAndSsim) {
    LUMIGRAPH_REQUIRE_CLI();
    const std::string a = write_test_image("lumigraph_compare_a.png", 100);
    const std::string b = write_test_image("lumigraph_compare_b.png", 110); // red off by 10: PSNR 32.902 dB
    CliResult r = run_cli("compare " + a + " " + b);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("PSNR 32.902 dB"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("SSIM"), std::string::npos) << r.output;
    r = run_cli("compare " + a + " " + b + " --json");
    EXPECT_EQ(r.output.rfind("{\"psnr\":32.902", 0), 0u) << r.output;
    r = run_cli("compare " + a + " " + a + " --json");
    EXPECT_EQ(r.output, "{\"psnr\":\"inf\",\"ssim\":1.000000}\n");
    std::filesystem::remove(a);
    std::filesystem::remove(b);
}

TEST(CompareCommand, MissingFileIsNamed) {
    LUMIGRAPH_REQUIRE_CLI();
    const std::string a = write_test_image("lumigraph_compare_c.png", 1);
    const CliResult r = run_cli("compare " + a + " /tmp/lumigraph_no_such_image.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("/tmp/lumigraph_no_such_image.png"), std::string::npos) << r.output;
    std::filesystem::remove(a);
}

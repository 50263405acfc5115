// SPDX-License-Identifier: MIT
// `lumigraph compare`: PSNR and SSIM between two image files.
#include "commands.h"

#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/image_file.h"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <string>

namespace lumigraph::cli {
namespace {

struct CompareOptions {
    std::string a, b;
    bool json = false;
};

void run_compare(const CompareOptions& opts) {
    const Image a = read_image(opts.a);
    const Image b = read_image(opts.b);
    if (a.width() != b.width() || a.height() != b.height())
        fail("{} is {}x{} but {} is {}x{}: compare needs images of the same size", opts.a, a.width(), a.height(), opts.b,
             b.width(), b.height());
    const double p = psnr(a, b), s = ssim(a, b);
    // Identical images have infinite PSNR, which JSON cannot hold as a number: it is written as the string "inf".
    if (opts.json) {
        const std::string psnr_text = std::isinf(p) ? std::string("\"inf\"") : fmt::format("{:.6f}", p);
        fmt::print("{{\"psnr\":{},\"ssim\":{:.6f}}}\n", psnr_text, s);
    } else {
        fmt::print("PSNR {} dB\nSSIM {:.6f}\n", std::isinf(p) ? std::string("inf") : fmt::format("{:.3f}", p), s);
    }
}

} // namespace

void add_compare_command(CLI::App& app) {
    auto opts = std::make_shared<CompareOptions>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "PSNR (dB, RGB, peak 255) and SSIM between two PNG or JPEG images of the same size");
    cmd->add_option("a", opts->a, "first image")->required();
    cmd->add_option("b", opts->b, "second image")->required();
    cmd->add_flag("--json", opts->json,
                  "print {\"psnr\":P,\"ssim\":S}; identical images give \"psnr\":\"inf\" (a string)");
    cmd->callback([opts] { run_compare(*opts); });
}

} // namespace lumigraph::cli

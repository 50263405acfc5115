// SPDX-License-Identifier: MIT
// `lumigraph compare`: PSNR and SSIM between two image files, or between same-named PNGs of two folders.
#include "commands.h"

#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/json_file.h"
#include "lumigraph/io/image_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace lumigraph::cli {
namespace {

struct CompareOptions {
    std::string a, b;
    bool json = false;
};

struct Scores {
    double psnr, ssim;
};

Scores compare_files(const std::string& path_a, const std::string& path_b) {
    const Image a = read_image(path_a);
    const Image b = read_image(path_b);
    if (a.width() != b.width() || a.height() != b.height())
        fail("{} is {}x{} but {} is {}x{}: compare needs images of the same size", path_a, a.width(), a.height(),
             path_b, b.width(), b.height());
    return {psnr(a, b), ssim(a, b)};
}

// Identical images have infinite PSNR, which JSON cannot hold as a number: it is written as the string "inf".
nlohmann::json psnr_json(double p) {
    return std::isinf(p) ? nlohmann::json("inf") : nlohmann::json(p);
}
std::string psnr_text(double p) {
    return std::isinf(p) ? std::string("inf") : fmt::format("{:.3f}", p);
}

/// Every *.png of folder a against the file of the same name in folder b.
void compare_folders(const CompareOptions& opts) {
    namespace fs = std::filesystem;
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(opts.a))
        if (entry.is_regular_file() && entry.path().extension() == ".png")
            names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    if (names.empty()) fail("{}: no .png files to compare", opts.a);
    nlohmann::json frames = nlohmann::json::array();
    double sum_psnr = 0, sum_ssim = 0, worst = INFINITY;
    for (const std::string& name : names) {
        const fs::path other = fs::path(opts.b) / name;
        if (!fs::exists(other)) fail("{}: missing, but {} has {}", other.string(), opts.a, name);
        const Scores s = compare_files((fs::path(opts.a) / name).string(), other.string());
        sum_psnr += s.psnr;
        sum_ssim += s.ssim;
        worst = std::min(worst, s.psnr);
        frames.push_back({{"name", utf8_or_escaped(name)}, {"psnr", psnr_json(s.psnr)}, {"ssim", s.ssim}});
        if (!opts.json) fmt::print("{}: PSNR {} dB, SSIM {:.4f}\n", name, psnr_text(s.psnr), s.ssim);
    }
    const double n = double(names.size());
    if (opts.json) {
        const nlohmann::json j{{"mean_psnr", psnr_json(sum_psnr / n)},
                               {"worst_psnr", psnr_json(worst)},
                               {"mean_ssim", sum_ssim / n},
                               {"frames", frames}};
        fmt::print("{}\n", j.dump());
    } else {
        fmt::print("mean over {} images: PSNR {} dB (worst {}), SSIM {:.4f}\n", names.size(), psnr_text(sum_psnr / n),
                   psnr_text(worst), sum_ssim / n);
    }
}

void run_compare(const CompareOptions& opts) {
    const bool dir_a = std::filesystem::is_directory(opts.a), dir_b = std::filesystem::is_directory(opts.b);
    if (dir_a != dir_b) fail("compare needs two images or two folders, got {} and {}", opts.a, opts.b);
    if (dir_a) return compare_folders(opts);
    const Scores s = compare_files(opts.a, opts.b);
    if (opts.json)
        fmt::print("{}\n", nlohmann::json{{"psnr", psnr_json(s.psnr)}, {"ssim", s.ssim}}.dump());
    else
        fmt::print("PSNR {} dB\nSSIM {:.6f}\n", psnr_text(s.psnr), s.ssim);
}

} // namespace

void add_compare_command(CLI::App& app) {
    auto opts = std::make_shared<CompareOptions>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "PSNR (dB, RGB, peak 255) and SSIM between two images of the same size, or two folders of PNGs");
    cmd->add_option("a", opts->a, "first image (or folder)")->required();
    cmd->add_option("b", opts->b, "second image (or folder)")->required();
    cmd->add_flag("--json", opts->json,
                  "print {\"psnr\":P,\"ssim\":S}; identical images give \"psnr\":\"inf\" (a string)");
    cmd->callback([opts] { run_compare(*opts); });
}

} // namespace lumigraph::cli

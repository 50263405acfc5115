// SPDX-License-Identifier: MIT
// `lumigraph montage A.png B.png ... [--columns N] -o SHEET.png`: a contact sheet of images side by side.
#include "commands.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/contact_sheet.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/image_file.h"
#include "lumigraph/io/png_file.h"

#include <fmt/core.h>

#include <memory>

namespace lumigraph::cli {
namespace {

struct MontageArgs {
    std::vector<std::string> inputs;
    int columns = 2;
    int gap = 4;
    std::string output;
};

void run_montage(const MontageArgs& a) {
    if (a.columns < 1) fail("--columns {} must be at least 1", a.columns);
    check_outputs({a.output}, a.inputs);
    std::vector<Image> images;
    for (const std::string& path : a.inputs) images.push_back(read_image(path));
    const Image sheet = make_contact_sheet(images, a.columns, a.gap);
    write_png(a.output, sheet);
    fmt::print("{}: {} images, {}x{}\n", a.output, images.size(), sheet.width(), sheet.height());
}

} // namespace

void add_montage_command(CLI::App& app) {
    auto args = std::make_shared<MontageArgs>();
    CLI::App* cmd = app.add_subcommand("montage", "lay images out in a grid (a contact sheet)");
    cmd->add_option("images", args->inputs, "PNG or JPEG images, row by row")->required();
    cmd->add_option("--columns", args->columns, "images per row")->capture_default_str();
    cmd->add_option("--gap", args->gap, "pixels between images")->capture_default_str();
    cmd->add_option("-o,--output", args->output, "output PNG")->required();
    cmd->callback([args] { run_montage(*args); });
}

} // namespace lumigraph::cli

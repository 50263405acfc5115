// SPDX-License-Identifier: MIT
// `lumigraph path orbit|wobble --frames N [--light-field FILE] -o path.json`: camera paths inside the viewing region.
#include "commands.h"
#include "option_values.h"

#include "lumigraph/core/atomic_file.h"

#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/lightfield/camera_paths.h"

#include <fmt/core.h>

#include <cstdio>
#include <memory>

namespace lumigraph::cli {
namespace {

struct PathArgs {
    std::string kind;
    int frames = 60;
    std::string light_field;
    std::string size = "512x512";
    double fov_deg = 36.0;
    std::string output;
};

void run_path(const PathArgs& a) {
    const auto kind = parse_path_kind(a.kind);
    if (!kind) fail("path kind '{}' is not one of: orbit, wobble", a.kind);
    const auto [w, h] = count_pair_option(a.size, "--size", 1, max_image_side, "512x512");
    if (a.frames < 1 || a.frames > max_path_frames) fail("--frames {} is outside 1..{}", a.frames, max_path_frames);
    if (!(a.fov_deg >= min_fov_deg && a.fov_deg < 180)) fail("--fov {} is outside [{}, 180)", a.fov_deg, min_fov_deg);
    check_outputs({a.output}, {a.light_field});
    // The path frames slab 0 of the light field (its geometry only), or the paper's benchmark slab.
    const SlabGeometry slab = a.light_field.empty() ? benchmark_slab_geometry(32, 32, 256, 256)
                                                    : read_container_info(a.light_field).slabs.at(0);
    std::vector<Camera> path;
    try {
        path = make_camera_path(*kind, slab, a.frames, w, h, a.fov_deg);
    } catch (const Error& e) {
        if (a.light_field.empty()) throw;
        fail("--light-field {}: {}", a.light_field, e.what());
    }
    write_camera_path_file(a.output, path);
    fmt::print("{}: {} {} cameras, {}x{}, {} deg\n", a.output, a.frames, a.kind, w, h, a.fov_deg);
}

} // namespace

void add_path_command(CLI::App& app) {
    auto args = std::make_shared<PathArgs>();
    CLI::App* cmd = app.add_subcommand("path", "write a deterministic camera path (JSON list of cameras)");
    cmd->add_option("kind", args->kind, "orbit or wobble")->required();
    cmd->add_option("--frames", args->frames, "number of cameras")->capture_default_str();
    cmd->add_option("--light-field", args->light_field, "frame slab 0 of this container (default: benchmark slab)");
    cmd->add_option("--size", args->size, "image size WxH")->capture_default_str();
    cmd->add_option("--fov", args->fov_deg, "vertical field of view in degrees")->capture_default_str();
    cmd->add_option("-o,--output", args->output, "output JSON file")->required();
    cmd->callback([args] { run_path(*args); });
}

} // namespace lumigraph::cli

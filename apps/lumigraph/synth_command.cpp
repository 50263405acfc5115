// SPDX-License-Identifier: MIT
// `lumigraph synth`: ray-trace a procedural scene into a light field container.
#include "commands.h"
#include "option_values.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/progress_bar.h"
#include "lumigraph/io/container.h"
#include "lumigraph/synth/synthesize.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace lumigraph::cli {
namespace {

struct SynthOptions {
    std::string scene;
    std::string st = "32x32";
    std::string uv = "256x256";
    int slabs = 1;
    int threads = 0;
    bool depth = false;
    std::string output;
};

void run_synth(const SynthOptions& opts) {
    const auto [ns, nt] = count_pair_option(opts.st, "--st", 2, max_st_nodes_per_axis, "32x32");
    const auto [nu, nv] = count_pair_option(opts.uv, "--uv", 1, max_uv_samples_per_axis, "256x256");
    if (opts.slabs < 1 || opts.slabs > max_slabs) fail("--slabs {} is outside 1..{}", opts.slabs, max_slabs);
    std::unique_ptr<Scene> scene;
    try {
        scene = make_scene(opts.scene);
    } catch (const Error& e) {
        fail("--scene: {}", e.what());
    }
    const int threads = threads_option(opts.threads);
    const std::vector<SlabGeometry> geometries = box_slab_geometries(opts.slabs, ns, nt, nu, nv);
    check_total_sample_memory(geometries, fmt::format("--st {} --uv {} --slabs {}", opts.st, opts.uv, opts.slabs));

    WorkerPool pool(threads);
    const auto start = std::chrono::steady_clock::now();
    LightField light_field;
    {
        check_outputs({opts.output}, {}); // before a minute of work, not after
        ProgressBar bar("synth " + opts.scene);
        light_field = synthesize_light_field(
            *scene, geometries, pool, [&](double f) { bar.update(f); }, opts.depth);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double rays = double(light_field.sample_bytes() / sizeof(Rgba8));
    fmt::print("synthesized scene {}: {} slab(s) of {}x{}x{}x{}, {:.0f} rays in {:.2f} s ({:.2f} Mrays/s, {} "
               "threads)\n",
               opts.scene, opts.slabs, ns, nt, nu, nv, rays, seconds, rays / seconds / 1e6, pool.thread_count());
    write_light_field(opts.output, light_field);
    fmt::print("wrote {} ({} bytes of samples{})\n", opts.output, light_field.sample_bytes(),
               opts.depth ? " and their depth maps" : "");
}

} // namespace

void add_synth_command(CLI::App& app) {
    auto opts = std::make_shared<SynthOptions>();
    CLI::App* cmd = app.add_subcommand("synth", "ray-trace a procedural scene into a light field container");
    cmd->add_option("--scene", opts->scene, "scene name: fruit, plane or depth")->required();
    cmd->add_option("--st", opts->st, "ST nodes per slab, NSxNT (each >= 2)")->capture_default_str();
    cmd->add_option("--uv", opts->uv, "UV samples per node image, NUxNV (each >= 1)")->capture_default_str();
    cmd->add_option("--slabs", opts->slabs, "slabs around the object, 1..6 (1 = the paper's benchmark slab)")
        ->capture_default_str();
    cmd->add_option("--threads", opts->threads, "worker threads (0 = all hardware threads)")->capture_default_str();
    cmd->add_flag("--depth", opts->depth,
                  "also store each sample's ray-traced depth (slab-space z; the container's depth dataset)");
    cmd->add_option("-o,--output", opts->output, "output container file")->required();
    cmd->callback([opts] { run_synth(*opts); });
}

} // namespace lumigraph::cli

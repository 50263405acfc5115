// SPDX-License-Identifier: MIT
// `lumigraph truth`: ray-trace the ground-truth image of a procedural scene for a camera.
#include "commands.h"

#include "camera_options.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/synth/truth.h"

#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <string>

namespace lumigraph::cli {
namespace {

struct TruthOptions {
    std::string scene;
    CameraOptions camera;
    int threads = 0;
    std::string output;
};

void run_truth(const TruthOptions& opts) {
    std::unique_ptr<Scene> scene;
    try {
        scene = make_scene(opts.scene);
    } catch (const Error& e) {
        fail("--scene: {}", e.what());
    }
    const Camera camera = opts.camera.resolve();
    WorkerPool pool(WorkerPool::resolve_thread_count(opts.threads));
    const auto start = std::chrono::steady_clock::now();
    const Image image = render_truth(*scene, camera, pool);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_png(opts.output, image);
    fmt::print("wrote {} ({}x{}, traced in {:.3f} s)\n", opts.output, image.width(), image.height(), seconds);
}

} // namespace

void add_truth_command(CLI::App& app) {
    auto opts = std::make_shared<TruthOptions>();
    CLI::App* cmd = app.add_subcommand("truth", "ray-trace the ground-truth image of a procedural scene");
    cmd->add_option("--scene", opts->scene, "scene name: fruit, plane or depth")->required();
    opts->camera.add_to(*cmd);
    cmd->add_option("--threads", opts->threads, "worker threads (0 = all hardware threads)")->capture_default_str();
    cmd->add_option("-o,--output", opts->output, "output PNG file")->required();
    cmd->callback([opts] { run_truth(*opts); });
}

} // namespace lumigraph::cli

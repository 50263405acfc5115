// SPDX-License-Identifier: MIT
// `lumigraph truth`: ray-trace the ground-truth image of a procedural scene for a camera.
#include "commands.h"
#include "option_values.h"

#include "camera_options.h"
#include "frame_sequence.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/io/png_write_queue.h"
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
    std::string path_file;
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
    const FrameSequence seq = resolve_frame_sequence(opts.camera, opts.path_file, opts.output, {}, {});
    WorkerPool pool(threads_option(opts.threads));
    const auto start = std::chrono::steady_clock::now();
    // A path's frames are encoded (fast) on a writer thread while the next ones are traced.
    PngWriteQueue writer(1, 2, seq.cameras.size() > 1 ? PngEncoding::fast : PngEncoding::small);
    for (std::size_t i = 0; i < seq.cameras.size(); ++i) {
        throw_if_interrupted(
            fmt::format("stopped before frame {} of {}; the frames before it are written", i, seq.cameras.size()));
        Image frame;
        try {
            frame = render_truth(*scene, seq.cameras[i], pool);
        } catch (const Interrupted&) {
            if (seq.cameras.size() == 1) throw;
            throw Interrupted(fmt::format("interrupted: stopped in frame {} of {}; the frames before it are written", i,
                                          seq.cameras.size()));
        }
        writer.push(seq.outputs[i], std::move(frame));
    }
    writer.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (seq.cameras.size() == 1)
        fmt::print("wrote {} ({}x{}, traced in {:.3f} s)\n", opts.output, seq.cameras[0].width, seq.cameras[0].height,
                   seconds);
    else
        fmt::print("wrote {} frames to {} ({}x{}, traced in {:.3f} s)\n", seq.cameras.size(), opts.output,
                   seq.cameras[0].width, seq.cameras[0].height, seconds);
}

} // namespace

void add_truth_command(CLI::App& app) {
    auto opts = std::make_shared<TruthOptions>();
    CLI::App* cmd = app.add_subcommand("truth", "ray-trace the ground-truth image of a procedural scene");
    cmd->add_option("--scene", opts->scene, "scene name: fruit, plane or depth")->required();
    opts->camera.add_to(*cmd);
    cmd->add_option("--threads", opts->threads, "worker threads (0 = all hardware threads)")->capture_default_str();
    cmd->add_option("--path", opts->path_file, "camera path JSON: traces every camera into the -o folder");
    cmd->add_option("-o,--output", opts->output, "output PNG file (or folder with --path)")->required();
    cmd->callback([opts] { run_truth(*opts); });
}

} // namespace lumigraph::cli

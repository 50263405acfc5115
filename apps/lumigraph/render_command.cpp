// SPDX-License-Identifier: MIT
// `lumigraph render FILE --method M --basis B <camera> -o OUT.png` or `--path path.json -o DIR/`.
#include "camera_options.h"
#include "commands.h"
#include "frame_sequence.h"

#include "lumigraph/analysis/tile_cache.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/render/renderer_registry.h"
#ifdef LUMIGRAPH_WITH_GL
#include "lumigraph/render/gl/gl_renderer.h"
#endif

#include <fmt/core.h>

#include <algorithm>
#include <memory>

namespace lumigraph::cli {
namespace {

struct RenderArgs {
    std::string input;
    std::string method = "rt";
    std::string basis = "bilinear";
    int threads = 0;
    std::string path_file;
    std::string output;
    double sw_scale = 1.0;
    std::string dump_intermediate;
    CameraOptions camera;
    GlOptions gl;
    std::string stats_file;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

void run_render(const RenderArgs& a) {
    const auto basis = parse_basis(a.basis);
    if (!basis) fail("--basis '{}' is not one of: constant, linear, bilinear, cubic", a.basis);
    const FrameSequence seq = resolve_frame_sequence(a.camera, a.path_file, a.output,
                                                     {a.stats_file, a.dump_intermediate}, {a.input});
    const LightField lf = read_light_field(a.input);
    validate_gl_options(a.gl);
    WorkerPool pool(WorkerPool::resolve_thread_count(a.threads));
    RenderOptions options;
    options.basis = *basis;
    options.sw_scale = a.sw_scale;
    options.gl = a.gl;
    const auto renderer = make_renderer(a.method, lf, options, pool);
    if (!a.dump_intermediate.empty() && a.method != "sw")
        fail("--dump-intermediate needs --method sw (method '{}' has no intermediate image)", a.method);
    Image image;
    std::vector<double> ms;
    std::vector<FrameStats> stats;
    auto sink = [&](std::size_t i, const Image& frame, const FrameStats& s) {
        ms.push_back(s.milliseconds);
        stats.push_back(s);
        throw_if_interrupted(fmt::format("stopped before writing frame {} of {}; the frames before it are written", i,
                                         seq.cameras.size()));
        write_png(seq.outputs[i], frame);
    };
#ifdef LUMIGRAPH_WITH_GL
    if (auto* gl = dynamic_cast<GlRenderer*>(renderer.get())) {
        gl->render_sequence(seq.cameras, sink); // compositing overlapped with the next frame
    } else
#endif
        for (std::size_t i = 0; i < seq.cameras.size(); ++i) {
            throw_if_interrupted(
                fmt::format("stopped before frame {} of {}; the frames before it are written", i, seq.cameras.size()));
            const FrameStats s = renderer->render(seq.cameras[i], image);
            sink(i, image, s);
        }
    if (!a.stats_file.empty()) write_frame_stats_file(a.stats_file, stats);
    if (!a.dump_intermediate.empty()) {
        const Image* sheared = renderer->intermediate();
        if (!sheared) fail("--dump-intermediate: no slab could contribute to the view, so there is no sheared image");
        write_png(a.dump_intermediate, *sheared);
    }
    const auto& cameras = seq.cameras;
    const double med = median(ms);
    fmt::print("{} {} {}x{}: {} frame{} on {} thread{}, median {:.3f} ms ({:.1f} frames/s)\n", renderer->method(),
               basis_name(*basis), cameras[0].width, cameras[0].height, cameras.size(), cameras.size() == 1 ? "" : "s",
               pool.thread_count(), pool.thread_count() == 1 ? "" : "s", med, med > 0 ? 1000.0 / med : 0.0);
}

} // namespace

void add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "reconstruct a view (or a camera path) from a light field");
    cmd->add_option("file", args->input, "light field container (.h5)")->required();
    cmd->add_option("--method", args->method, "reconstruction method: rt, sw or gl")->capture_default_str();
    cmd->add_option("--basis", args->basis, "ST basis: constant, linear, bilinear, cubic")->capture_default_str();
    cmd->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
    cmd->add_option("--path", args->path_file, "camera path JSON: renders every camera into the -o folder");
    cmd->add_option("-o,--output", args->output, "output PNG (or folder with --path)")->required();
    cmd->add_option("--sw-scale", args->sw_scale,
                    "sw: multiplies the intermediate resolution the rule picks (docs/architecture.md), 1/16..16")
        ->capture_default_str();
    cmd->add_option("--dump-intermediate", args->dump_intermediate,
                    "sw: also write the sheared image on the ST plane (paper figure 7a; the last frame's) to this PNG");
    cmd->add_option("--pipes", args->gl.pipes, "gl: render contexts, one thread each")->capture_default_str();
    cmd->add_option("--tiles", args->gl.tiles, "gl: UV tiles per node image side")->capture_default_str();
    cmd->add_option("--cache-mb", args->gl.cache_mb, "gl: texture cache budget per pipe, MiB")->capture_default_str();
    cmd->add_option("--max-textures", args->gl.max_texture_objects, "gl: texture objects per pipe, at most")
        ->capture_default_str();
    cmd->add_option("--stats", args->stats_file, "write per-frame statistics (texels, ms) to this JSON file");
    args->camera.add_to(*cmd);
    cmd->callback([args] { run_render(*args); });
}

} // namespace lumigraph::cli

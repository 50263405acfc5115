// SPDX-License-Identifier: MIT
// `lumigraph render FILE --method M --basis B <camera> -o OUT.png` or `--path path.json -o DIR/`.
#include "camera_options.h"
#include "commands.h"
#include "frame_sequence.h"
#include "option_values.h"

#include "lumigraph/analysis/frame_benchmark.h"
#include "lumigraph/analysis/frame_stats_json.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/io/png_write_queue.h"
#include "lumigraph/render/decoded/renderable_light_field.h"
#include "lumigraph/render/renderer_registry.h"
#ifdef LUMIGRAPH_WITH_MPI
#include "lumigraph/distributed/distributed_renderer.h"
#include "mpi_job.h"
#endif

#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

namespace lumigraph::cli {
namespace {

struct RenderArgs {
    std::string input;
    std::string method = "rt";
    std::string basis = "bilinear";
    std::string depth = "plane";
    int depth_vote = auto_depth_vote_radius;
    int threads = 0;
    std::string path_file;
    std::string output;
    std::string dump_intermediate;
    CameraOptions camera;
    LensOptions lens;
    MethodFlags method_flags{renderer_methods()};
    std::string stats_file;
    DecodeFlags decode;
    bool distributed = false;
    std::string memory_limit;
};

void run_render(const RenderArgs& a) {
    RenderOptions options;
    options.basis = basis_option(a.basis);
    const MethodSpec& method = method_option(a.method);
    options.method = a.method_flags.values_for(method);
    options.depth_vote_radius = a.depth_vote;
    check_render_options(options); // before the light field is read
    const bool has_intermediate =
        std::find(method.layers.begin(), method.layers.end(), "intermediate") != method.layers.end();
    if (a.output.empty() && a.stats_file.empty())
        fail("render needs -o (an output PNG, or a folder with --path), or --stats alone to time frames unwritten");
    if (!a.dump_intermediate.empty() && !has_intermediate)
        fail("--dump-intermediate needs --method sw (method '{}' has no intermediate image)", a.method);
    FrameSequence seq =
        resolve_frame_sequence(a.camera, a.path_file, a.output, {a.stats_file, a.dump_intermediate}, {a.input});
    a.lens.apply(seq.cameras);
    WorkerPool pool(threads_option(a.threads));
    const DecodeMode decode = decode_mode_of(a.decode.mode);
    const RenderableLightField lf(a.input, method.name, decode, a.decode.budget_bytes(), pool.thread_count(),
                                  memory_limit_option(a.memory_limit));
    options.depth = depth_source_option(a.depth, lf.light_field(), a.input);
    const auto renderer = lf.make_renderer(method.name, options, pool);
    std::vector<double> ms;
    std::vector<FrameStats> stats;
    // Frames arrive in order; where the method overlaps frames (gl), the next one renders while this one is handed
    // over. A path's frames are encoded (fast) on a writer thread while the next ones render; one frame is written
    // as small as zlib makes it. With --stats and no -o, frames are timed and dropped, never encoded.
    const bool sequence = !a.path_file.empty();
    PngWriteQueue writer(1, 2, sequence ? PngEncoding::fast : PngEncoding::small);
    renderer->render_sequence(seq.cameras, [&](std::size_t i, const Image& frame, const FrameStats& s) {
        ms.push_back(s.milliseconds);
        stats.push_back(s);
        throw_if_interrupted(fmt::format("stopped before writing frame {} of {}; the frames before it are written", i,
                                         seq.cameras.size()));
        if (!seq.outputs[i].empty()) writer.push(seq.outputs[i], frame);
    });
    writer.finish();
    if (!a.stats_file.empty()) write_frame_stats_file(a.stats_file, stats);
    if (!a.dump_intermediate.empty()) {
        const Image* sheared = renderer->layer("intermediate");
        if (!sheared) fail("--dump-intermediate: no slab could contribute to the view, so there is no sheared image");
        write_png(a.dump_intermediate, *sheared);
    }
    const auto& cameras = seq.cameras;
    const double med = median(ms);
    fmt::print("{} {} {}x{}: {} frame{} on {} thread{}, median {:.3f} ms ({:.1f} frames/s)\n", renderer->method(),
               basis_name(options.basis), cameras[0].width, cameras[0].height, cameras.size(),
               cameras.size() == 1 ? "" : "s", pool.thread_count(), pool.thread_count() == 1 ? "" : "s", med,
               med > 0 ? 1000.0 / med : 0.0);
    if (const DecodedTileCache* cache = lf.cache()) {
        double decoded = 0, peak_mib = 0;
        std::vector<double> decode_ms;
        for (const FrameStats& s : stats) {
            decoded += s.counters.get("decoded_tiles");
            decode_ms.push_back(s.counters.get("decode_ms"));
            peak_mib = std::max(peak_mib, s.counters.get("resident_mib"));
        }
        fmt::print("decoded on demand: {:.0f} bands ({} of {} rows each) in all, median {:.3f} ms of decoding per "
                   "frame, at most {:.1f} MiB resident (budget {:.0f} MiB)\n",
                   decoded, std::min(cache->layout().v_grid(0).size, cache->light_field().slab(0).geometry().nv),
                   cache->light_field().slab(0).geometry().nv, median(decode_ms), peak_mib,
                   double(cache->budget_bytes()) / (1 << 20));
    }
}

#ifdef LUMIGRAPH_WITH_MPI
/// The body of a distributed render on every rank (rank 0 writes every output); failures agreed in DistributedRenderer.
void render_distributed_on(const MpiWorld& world, const RenderArgs& a) {
    RenderOptions options;
    const MethodSpec* method = nullptr;
    std::optional<FrameSequence> seq;
    std::vector<Camera> cameras;
    std::uint64_t memory_limit = 0;
    world.agree_on([&] {
        memory_limit = memory_limit_option(a.memory_limit);
        options.basis = basis_option(a.basis);
        method = &method_option(a.method);
        options.method = a.method_flags.values_for(*method);
        options.depth_vote_radius = a.depth_vote;
        check_render_options(options);
        const bool has_intermediate =
            std::find(method->layers.begin(), method->layers.end(), "intermediate") != method->layers.end();
        if (!a.dump_intermediate.empty() && !has_intermediate)
            fail("--dump-intermediate needs --method sw (method '{}' has no intermediate image)", a.method);
        // Rank 0 checks (and makes) the outputs; the others only need the cameras.
        if (world.rank() == 0) {
            seq.emplace(resolve_frame_sequence(a.camera, a.path_file, a.output, {a.stats_file, a.dump_intermediate},
                                               {a.input}));
            cameras = seq->cameras;
        } else {
            cameras =
                a.path_file.empty() ? std::vector<Camera>{a.camera.resolve()} : read_camera_path_file(a.path_file);
        }
        a.lens.apply(cameras);
        for (const Camera& c : cameras)
            if (c.has_lens())
                fail("--distributed: the ranks' partial sums have no lens yet (focal plane {}, aperture {}): render "
                     "in one process",
                     c.focal_plane_z, c.aperture);
        if (a.depth != "plane") fail("--distributed: --depth {} is not supported yet (plane only)", a.depth);
        if (a.output.empty()) fail("--distributed needs -o (an output PNG, or a folder with --path)");
    });
    WorkerPool pool(threads_option(a.threads));
    DistributedRenderer renderer(world, a.input, method->name, options, pool, memory_limit);
    const bool root = world.rank() == 0;
    const bool sequence = !a.path_file.empty();
    std::optional<PngWriteQueue> writer;
    if (root) writer.emplace(1, 2, sequence ? PngEncoding::fast : PngEncoding::small);
    std::vector<double> ms;
    std::vector<FrameStats> stats;
    // Frame i is composited while frame i + 1 renders; rank 0 writes each as it arrives.
    renderer.render_sequence(cameras, [&](std::size_t i, const Image& frame, const DistributedFrame& f) {
        if (!root) return;
        ms.push_back(f.stats.milliseconds);
        stats.push_back(f.stats);
        writer->push(seq->outputs[i], frame);
    });
    if (!root) return;
    writer->finish();
    if (!a.stats_file.empty()) write_frame_stats_file(a.stats_file, stats);
    if (!a.dump_intermediate.empty()) {
        const Image* sheared = renderer.renderer().layer("intermediate");
        if (!sheared) fail("--dump-intermediate: no slab could contribute to the view, so there is no sheared image");
        write_png(a.dump_intermediate, *sheared);
    }
    const double med = median(ms);
    fmt::print("{} {} {}x{} on {} ranks: {} frame{} on {} thread{} each, median {:.3f} ms ({:.1f} frames/s)\n",
               method->name, basis_name(options.basis), cameras[0].width, cameras[0].height, world.size(),
               cameras.size(), cameras.size() == 1 ? "" : "s", pool.thread_count(), pool.thread_count() == 1 ? "" : "s",
               med, med > 0 ? 1000.0 / med : 0.0);
}

#endif

} // namespace

void add_render_command(CLI::App& app) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "reconstruct a view (or a camera path) from a light field");
    cmd->add_option("file", args->input, "light field container (.h5)")->required();
    cmd->add_option("--method", args->method, "reconstruction method: " + renderer_method_names())
        ->capture_default_str();
    cmd->add_option("--basis", args->basis, "ST basis: " + basis_names())->capture_default_str();
    cmd->add_option(
           "--depth", args->depth,
           "focus of each node's UV lookup: plane (the UV plane) or stored (the file's depth maps; rt, sw, gl)")
        ->capture_default_str();
    cmd->add_option("--depth-vote", args->depth_vote, depth_vote_help("--depth stored"))->capture_default_str();
    cmd->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
    cmd->add_option("--path", args->path_file, "camera path JSON: renders every camera into the -o folder");
    cmd->add_option("-o,--output", args->output,
                    "output PNG (or folder with --path); may be left out with --stats, which then times frames only");
    cmd->add_option("--dump-intermediate", args->dump_intermediate,
                    "sw: also write the sheared image on the ST plane (paper figure 7a; the last frame's) to this PNG");
    args->method_flags.add_to(*cmd);
    cmd->add_option("--stats", args->stats_file,
                    "write per-frame statistics (ms, pixels, covered, the method's counters) to this JSON file");
    args->camera.add_to(*cmd);
    args->decode.add_to(*cmd);
    args->lens.add_to(*cmd);
    cmd->add_option("--memory-limit", args->memory_limit,
                    "most bytes of samples this process (with --distributed: each rank) may hold, e.g. 512M; a light "
                    "field (a rank's share) that needs more is refused before it is decoded; a compressed one renders "
                    "within it through rt's and sw's decoded-tile cache (docs/distributed.md, docs/compression.md)");
#ifdef LUMIGRAPH_WITH_MPI
    cmd->add_flag("--distributed", args->distributed,
                  "render across the ranks of an MPI job (mpirun -np N lumigraph render ... --distributed): each rank "
                  "holds a share of the ST nodes, rank 0 writes the outputs (docs/distributed.md)");
#endif
    cmd->callback([args] {
#ifdef LUMIGRAPH_WITH_MPI
        if (args->distributed) return run_mpi_job([&](const MpiWorld& world) { render_distributed_on(world, *args); });
#endif
        run_render(*args);
    });
}

} // namespace lumigraph::cli

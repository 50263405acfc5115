// SPDX-License-Identifier: MIT
// `lumigraph bench gl`: the paper's tables 2-5 (fps by pipes x tiles, megatexels by tiles) on its two data sets,
// synthesized, replaying a deterministic interactive-like camera path; with --light-field, the same measurements on
// a real light field from a given camera or path, frames never encoded.
#include "gl_bench_command.h"
#include "option_values.h"

#include "lumigraph/analysis/frame_benchmark.h"
#include "lumigraph/analysis/tile_access.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/lightfield/camera_paths.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/render/tiled/gl_options.h"
#ifdef LUMIGRAPH_WITH_GL
#include "lumigraph/render/gl/egl_context.h"
#endif

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace lumigraph::cli {

#ifdef LUMIGRAPH_WITH_GL
namespace {

/// One of the paper's data sets and its published figures.
struct DataSet {
    const char* name;
    int slabs, nodes, samples;
    std::vector<int> tiles;
    int stats_pipes;                                   ///< the pipe count of its texel table
    std::map<std::pair<int, int>, double> paper_fps;   ///< (pipes, tiles) -> fps; absent: left blank in the paper
    std::map<int, std::array<double, 4>> paper_texels; ///< tiles -> used, bound, new, old
};

std::vector<DataSet> paper_data_sets() {
    DataSet small{"512MB: 2 slabs of 32x32x256x256", 2, 32, 256, {1, 2, 4}, 1, {}, {}};
    const double t2[4][3] = {
        {0.928, 2.327, 16.024}, {2.727, 16.252, 25.616}, {18.474, 38.164, 35.433}, {47.219, 41.89, 39.228}};
    const int pipes[4] = {1, 2, 4, 8};
    for (int p = 0; p < 4; ++p)
        for (int t = 0; t < 3; ++t) small.paper_fps[{pipes[p], small.tiles[t]}] = t2[p][t];
    small.paper_texels = {
        {1, {52.203, 15.747, 0.878, 0.872}}, {2, {23.120, 15.558, 0.697, 0.703}}, {4, {7.452, 7.115, 0.399, 0.402}}};
    DataSet large{"3GB: 3 slabs of 32x32x512x512", 3, 32, 512, {1, 2, 4, 8}, 8, {}, {}};
    large.paper_fps = {{{1, 8}, 2.006},  {{2, 4}, 0.921}, {{2, 8}, 8.256}, {{4, 2}, 0.823},  {{4, 4}, 4.246},
                       {{4, 8}, 14.019}, {{8, 1}, 0.752}, {{8, 2}, 2.153}, {{8, 4}, 22.559}, {{8, 8}, 18.505}};
    large.paper_texels = {{1, {385.065, 125.619, 6.637, 6.606}},
                          {2, {186.012, 119.279, 6.235, 6.254}},
                          {4, {64.582, 61.274, 4.148, 4.149}},
                          {8, {21.846, 19.641, 2.477, 2.478}}};
    return {small, large};
}

/// Node images of a procedural pattern: the cost of reconstruction does not depend on the values.
LightField pattern_light_field(const std::vector<SlabGeometry>& geometries) {
    std::vector<Slab> slabs;
    for (const SlabGeometry& g : geometries) {
        Slab s = Slab::allocate(g);
        for (int k = 0; k < g.nt; ++k)
            for (int i = 0; i < g.ns; ++i) {
                Rgba8* img = s.mutable_node_image(i, k);
                for (int l = 0; l < g.nv; ++l)
                    for (int j = 0; j < g.nu; ++j)
                        img[std::size_t(l) * g.nu + j] = {std::uint8_t(j * 7 + i), std::uint8_t(l * 5 + k),
                                                          std::uint8_t((j ^ l) + i * k), 255};
            }
        slabs.push_back(std::move(s));
    }
    return LightField(std::move(slabs));
}

struct Cell {
    double fps = 0;
    TexelStats texels;
};

/// The light field's frames rendered and dropped (no encoding): per pipes x tiles, the delivered frame rate and the
/// medians of the frame's time from submission to its composited image, of the slowest pipe's drawing and read-back
/// (render only), and of compositing, over every frame but the first (which uploads the tiles).
void run_light_field_bench(const GlBenchArgs& a, const Basis basis, WorkerPool& pool) {
    if (!a.path_file.empty() && !a.camera_file.empty()) fail("bench gl: give either --path or --camera, not both");
    if (a.frames < 2 || a.frames > 100000) fail("--frames {} is outside 2..100000", a.frames);
    std::vector<Camera> cameras;
    if (!a.path_file.empty()) {
        cameras = read_camera_path_file(a.path_file);
        if (cameras.size() < 2) fail("{}: bench gl needs a path of at least 2 cameras", a.path_file);
    } else {
        if (a.camera_file.empty()) fail("bench gl --light-field needs --path FILE or --camera FILE");
        cameras.assign(std::size_t(a.frames), read_camera_file(a.camera_file));
    }
    const LightField lf = read_light_field(a.light_field);
    fmt::print("{}: {} slab{}, {:.1f} MiB; {} frame{} of {}x{} from {}; frames are not encoded\n", a.light_field,
               lf.slab_count(), lf.slab_count() == 1 ? "" : "s", double(lf.sample_bytes()) / (1024.0 * 1024.0),
               cameras.size(), cameras.size() == 1 ? "" : "s", cameras[0].width, cameras[0].height,
               a.path_file.empty() ? "one camera" : a.path_file);
    fmt::print("{:>6} {:>6} {:>6} {:>10} {:>10} {:>10} {:>12} {:>10} {:>10} {:>10}\n", "filter", "pipes", "tiles",
               "frames/s", "frame ms", "pipe ms", "composite ms", "used Mtx", "upl. Mtx", "upl. MiB");
    for (int filter : a.texture_filters)
        for (int pipes : a.pipes)
            for (int tiles : a.tiles) {
                const RenderOptions o{basis, {}, GlOptions{pipes, tiles, a.cache_mb, 4096, filter != 0}.values()};
                const auto gl = make_renderer("gl", lf, o, pool);
                std::vector<double> frame_ms, pipe_ms, composite_ms;
                std::vector<TexelStats> texels;
                std::chrono::steady_clock::time_point first, last;
                gl->render_sequence(cameras, [&](std::size_t n, const Image&, const FrameStats& s) {
                    (n == 0 ? first : last) = std::chrono::steady_clock::now();
                    if (n == 0) return;
                    frame_ms.push_back(s.milliseconds);
                    pipe_ms.push_back(s.counters.get("pipe_ms"));
                    composite_ms.push_back(s.counters.get("composite_ms"));
                    texels.push_back(TexelStats::from(s.counters));
                });
                const TexelStats t = mean_texel_stats(texels);
                const double fps = double(cameras.size() - 1) / std::chrono::duration<double>(last - first).count();
                fmt::print("{:>6} {:>6} {:>6} {:>10.2f} {:>10.2f} {:>10.2f} {:>12.2f} {:>10.3f} {:>10.3f} {:>10.3f}\n",
                           filter, pipes, tiles, fps, median(frame_ms), median(pipe_ms), median(composite_ms), t.used,
                           t.uploaded, t.uploaded_mib);
            }
}

} // namespace
#endif

void run_gl_bench([[maybe_unused]] const GlBenchArgs& a) {
#ifdef LUMIGRAPH_WITH_GL
    const Basis basis = basis_option(a.basis);
    if (!(a.scale > 0 && a.scale <= 1)) fail("--scale {} is outside (0, 1]", a.scale);
    if (a.views < 2 || a.views > 100000) fail("--views {} is outside 2..100000", a.views);
    if (a.size < 1 || a.size > max_image_side) fail("--size {} is outside 1..{}", a.size, max_image_side);
    for (int p : a.pipes)
        if (p < 1 || p > 64) fail("--pipes {} is outside 1..64", p);
    if (!(a.cache_mb >= 1 && a.cache_mb <= 65536)) fail("--cache-mb {} is outside 1..65536", a.cache_mb);
    const GlInfo info = query_gl_info();
    WorkerPool pool(threads_option(a.threads));
    fmt::print("machine: {}\nGL: {} | {} ({})\n", machine_description(), info.renderer, info.version, info.platform);
    if (!a.light_field.empty()) {
        fmt::print("{} basis, {} MiB cache per pipe, {} compositing threads\n", basis_name(basis), a.cache_mb,
                   pool.thread_count());
        return run_light_field_bench(a, basis, pool);
    }
    fmt::print("{} basis, {}x{} window, {} views of a wobble path (averages over the last {}), scale {}, {} MiB "
               "cache per pipe, {} compositing threads\n",
               basis_name(basis), a.size, a.size, a.views, a.views - 1, a.scale, a.cache_mb, pool.thread_count());
    int table = 2; // tables 2 and 4 for the first data set, 3 and 5 for the second
    for (const DataSet& d : paper_data_sets()) {
        const int nodes = std::max(2, int(std::lround(d.nodes * a.scale)));
        const int samples = std::max(2, int(std::lround(d.samples * a.scale)));
        const auto geometries = box_slab_geometries(d.slabs, nodes, nodes, samples, samples);
        const LightField lf = pattern_light_field(geometries);
        const auto path = make_camera_path(PathKind::wobble, geometries[0], a.views, a.size, a.size, 36);
        fmt::print("\n{} (ours: {} slabs of {}x{}x{}x{}, {:.1f} MiB)\n", d.name, d.slabs, nodes, nodes, samples,
                   samples, double(lf.sample_bytes()) / (1024.0 * 1024.0));
        std::map<std::pair<int, int>, Cell> cells;
        for (int pipes : a.pipes)
            for (int tiles : d.tiles) {
                const RenderOptions o{basis, {}, GlOptions{pipes, tiles, a.cache_mb, 4096}.values()};
                const auto gl = make_renderer("gl", lf, o, pool);
                std::vector<TexelStats> texels;
                std::chrono::steady_clock::time_point first, last;
                gl->render_sequence(path, [&](std::size_t n, const Image&, const FrameStats& s) {
                    texels.push_back(TexelStats::from(s.counters));
                    (n == 0 ? first : last) = std::chrono::steady_clock::now();
                });
                Cell& c = cells[{pipes, tiles}];
                c.fps = double(path.size() - 1) / std::chrono::duration<double>(last - first).count();
                c.texels = mean_texel_stats(texels);
            }
        fmt::print("Table {}: average FPS, ours (paper's SGI Origin 2000, InfiniteReality pipes)\n{:>8}", table, "");
        for (int t : d.tiles) fmt::print("  {:>20}", fmt::format("{} tile{}", t, t == 1 ? "" : "s"));
        fmt::print("\n");
        for (int pipes : a.pipes) {
            fmt::print("{:>8}", fmt::format("{} pipe", pipes));
            for (int t : d.tiles) {
                const auto paper = d.paper_fps.find({pipes, t});
                fmt::print("  {:>20}",
                           fmt::format("{:.3f} ({})", cells[{pipes, t}].fps,
                                       paper == d.paper_fps.end() ? "-" : fmt::format("{:.3f}", paper->second)));
            }
            fmt::print("\n");
        }
        const int sp =
            std::find(a.pipes.begin(), a.pipes.end(), d.stats_pipes) != a.pipes.end() ? d.stats_pipes : a.pipes.back();
        fmt::print("Table {}: average megatexels per frame ({} pipe{}), ours (paper)\n{:>8}", table + 2, sp,
                   sp == 1 ? "" : "s", "");
        for (int t : d.tiles) fmt::print("  {:>20}", fmt::format("{} tile{}", t, t == 1 ? "" : "s"));
        fmt::print("\n");
        const char* rows[5] = {"used", "bound", "new", "old", "uploaded"};
        for (int r = 0; r < 5; ++r) {
            fmt::print("{:>8}", rows[r]);
            for (int t : d.tiles) {
                const TexelStats& s = cells[{sp, t}].texels;
                const double v[5] = {s.used, s.bound, s.added, s.dropped, s.uploaded};
                const auto paper = d.paper_texels.find(t);
                fmt::print("  {:>20}", r < 4 && paper != d.paper_texels.end()
                                           ? fmt::format("{:.3f} ({:.3f})", v[r], paper->second[std::size_t(r)])
                                           : fmt::format("{:.3f}", v[r]));
            }
            fmt::print("\n");
        }
        ++table;
    }
#else
    fail("bench gl: this build has no OpenGL (configure with -DLUMIGRAPH_WITH_GL=ON)");
#endif
}

} // namespace lumigraph::cli

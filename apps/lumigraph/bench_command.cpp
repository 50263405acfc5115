// SPDX-License-Identifier: MIT
// `lumigraph bench rt|sw|table1 [--json]`: the paper's Table 1 set-up (benchmark view and slab, 512^2 and 1024^2,
// 1 thread and all threads, median over 50 frames) with the paper's figures beside ours; `lumigraph bench gl
// [--scale S]`: tables 2-5 (docs/gl.md), or with --light-field FILE --path P.json|<camera>, render-only frames of real
// data.
#include "camera_options.h"
#include "commands.h"
#include "gl_bench_command.h"
#include "lumigraph_commit.h"
#ifdef LUMIGRAPH_WITH_MPI
#include "mpi_bench_command.h"
#endif
#include "option_values.h"

#include "lumigraph/analysis/frame_benchmark.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/render/cpu/rt_frame.h"
#include "lumigraph/render/cpu/sw_frame.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <memory>
#include <set>
#include <thread>

namespace lumigraph::cli {
namespace {

struct BenchArgs {
    std::string what;
    bool json = false;
    int frames = 50;
    std::string basis = "bilinear";
    std::string light_field;
    std::vector<int> sizes{512, 1024};
    std::vector<std::string> views{"benchmark", "rolled", "off-axis"};
    int threads = 0;
    MethodFlags method_flags{{renderer_method("rt"), renderer_method("sw")}};
    bool gathers = false;
    LensOptions lens; ///< rt, sw, table1: the benchmark view through this lens
    GlBenchArgs gl;
    std::string method = "rt";
};

void run_bench(const BenchArgs& a) {
    std::vector<std::string> methods;
    if (a.what == "gl") {
        GlBenchArgs g = a.gl;
        g.basis = a.basis;
        g.threads = a.threads;
        g.light_field = a.light_field;
        g.frames = a.frames;
        return run_gl_bench(g);
    }
    if (a.what == "mpi") {
#ifdef LUMIGRAPH_WITH_MPI
        MpiBenchArgs m;
        m.light_field = a.light_field;
        m.method = a.method;
        m.basis = a.basis;
        m.frames = a.frames;
        m.size = a.gl.size;
        m.threads = a.threads == 0 ? 1 : a.threads;
        m.json = a.json;
        return run_mpi_bench(m);
#else
        fail("bench mpi: this build has no MPI (LUMIGRAPH_WITH_MPI off or no MPI found)");
#endif
    }
    if (!a.gl.path_file.empty() || !a.gl.camera_file.empty())
        fail("bench {}: --path and --camera are for bench gl --light-field (rt and sw use the paper's view)", a.what);
    if (a.what == "rt")
        methods = {"rt"};
    else if (a.what == "sw")
        methods = {"sw"};
    else if (a.what == "table1")
        methods = {"rt", "sw"};
    else
        fail("bench '{}' is not one of: rt, sw, table1, gl, mpi", a.what);
    const Basis basis = basis_option(a.basis);
    if (a.frames < 1 || a.frames > 100000) fail("--frames {} is outside 1..100000", a.frames);
    for (int s : a.sizes)
        if (s < 1 || s > max_image_side) fail("--sizes {} is outside 1..{}", s, max_image_side);
    const int all = threads_option(a.threads);
    const std::vector<BenchmarkView> known = benchmark_views(1, 1);
    for (const std::string& v : a.views)
        if (std::none_of(known.begin(), known.end(), [&](const BenchmarkView& k) { return k.name == v; }))
            fail("--benchmark-views '{}' is not one of: benchmark, rolled, off-axis", v);

    // Reconstruction cost does not depend on the samples' values, so by default the quick-to-make `plane` scene
    // stands in for the paper's fruit at the paper's size, 32x32x256x256.
    LightField lf;
    if (a.light_field.empty()) {
        WorkerPool pool(all);
        lf = synthesize_light_field(*make_scene("plane"), {benchmark_slab_geometry(32, 32, 256, 256)}, pool);
    } else {
        lf = read_light_field(a.light_field);
    }
    auto lensed = [&](const Camera& c) {
        std::vector<Camera> one{c};
        a.lens.apply(one);
        return one[0];
    };
    const Camera lens = lensed(benchmark_camera(1, 1));
    std::set<int> thread_counts{1, all};
    std::vector<FrameBenchResult> results;
    // Sizes outermost and the methods and views side by side, so each rt/sw pair and each view's share of the
    // benchmark view's rate are measured close together in time.
    for (int size : a.sizes)
        for (int t : thread_counts)
            for (const std::string& method : methods) {
                RenderOptions options;
                options.basis = basis;
                options.method = a.method_flags.values_for(renderer_method(method), true);
                if (a.gathers) options.method.set("windows", 0);
                WorkerPool pool(t);
                const auto renderer = make_renderer(method, lf, options, pool);
                for (const BenchmarkView& view : benchmark_views(size, size)) {
                    if (std::find(a.views.begin(), a.views.end(), view.name) == a.views.end()) continue;
                    results.push_back(benchmark_frames(*renderer, lensed(view.camera), basis, t, a.frames));
                    results.back().view = view.name;
                }
            }
    if (a.json) {
        // What the figures were measured on: the commit, the CPU, the SIMD target the method dispatched to (threads
        // are each object's own).
        nlohmann::json j = to_json(results);
        const std::vector<int> cpus = allowed_cpus();
        for (auto& r : j) {
            r["commit"] = LUMIGRAPH_COMMIT;
            r["machine"] = cpu_model();
            r["hardware_threads"] = std::thread::hardware_concurrency();
            r["simd_target"] = r["method"] == "rt" ? detail::rt_simd_target() : detail::sw_simd_target();
            // Thread placement: the pool's threads are not pinned; the scheduler places them on these CPUs.
            r["cpus_allowed"] = cpus;
            r["threads_pinned"] = false;
            r["focal_plane_z"] = lens.focal_plane_z;
            r["aperture"] = lens.aperture;
        }
        fmt::print("{}\n", j.dump(1));
        return;
    }
    fmt::print("machine: {}; SIMD target: {} (rt), {} (sw)\n", machine_description(), detail::rt_simd_target(),
               detail::sw_simd_target());
    fmt::print("light field: {} ({} slab{}); views: the paper's benchmark, then rolled and off-axis ones (every pixel "
               "covered in each)\n",
               a.light_field.empty() ? "synthesized plane 32x32x256x256" : a.light_field, lf.slab_count(),
               lf.slab_count() == 1 ? "" : "s");
    if (lens.has_lens())
        fmt::print("lens: focal plane z = {}, aperture {} (the per-node path of rt and sw)\n", lens.focal_plane_z,
                   lens.aperture);
    fmt::print("{}", format_table1(results));
    for (const auto& r : results)
        if (r.view == "benchmark")
            fmt::print(
                "  {} {} {}^2 {} thread{}: median {:.1f} fps (min {:.1f}, max {:.1f}) = {:.1f} Mpixel/s; {:.0f}% of "
                "SIMD vectors fetched by windows\n",
                r.method, basis_name(r.basis), r.width, r.threads, r.threads == 1 ? "" : "s", r.fps_median, r.fps_min,
                r.fps_max, r.fps_median * r.width * r.height / 1e6, 100 * r.windowed_fraction);
    fmt::print("{}", format_view_rates(results));
    // Methods with two phases (sw) say where the frame's time goes.
    for (const auto& r : results)
        if (r.view == "benchmark" && r.counters.has("intermediate_ms"))
            fmt::print(
                "  {} {}^2 {} thread{}: scan conversion on the ST plane {:.2f} ms ({:.0f} texels), warp {:.2f} ms, "
                "frame {:.2f} ms (medians)\n",
                r.method, r.width, r.threads, r.threads == 1 ? "" : "s", r.counters.get("intermediate_ms"),
                r.counters.get("intermediate_texels"), r.counters.get("warp_ms"), 1000.0 / r.fps_median);
    for (int size : a.sizes)
        for (int t : thread_counts) {
            auto find = [&](const char* m) {
                return std::find_if(results.begin(), results.end(), [&](const FrameBenchResult& r) {
                    return r.view == "benchmark" && r.method == m && r.width == size && r.threads == t;
                });
            };
            const auto rt = find("rt"), sw = find("sw");
            if (rt != results.end() && sw != results.end() && rt->fps_median > 0)
                fmt::print("  SW/RT {}^2 {} thread{}: {:.2f}x (paper: {})\n", size, t, t == 1 ? "" : "s",
                           sw->fps_median / rt->fps_median, "about 1.8x");
        }
}

} // namespace

void add_bench_command(CLI::App& app) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* cmd = app.add_subcommand("bench", "benchmark a method in the paper's Table 1 set-up");
    cmd->add_option("what", args->what,
                    "rt, sw, table1 (both: the paper's Table 1), gl (tables 2-5) or mpi (under mpirun; "
                    "docs/distributed.md)")
        ->required();
    cmd->add_flag("--json", args->json, "print one JSON object per measurement");
    cmd->add_option("--frames", args->frames, "measured frames per cell")->capture_default_str();
    cmd->add_option("--basis", args->basis, "ST basis")->capture_default_str();
    cmd->add_option("--light-field", args->light_field, "container to use instead of the synthesized default");
    cmd->add_option("--sizes", args->sizes, "image sides")->delimiter(',')->capture_default_str();
    cmd->add_option("--benchmark-views", args->views, "rt, sw: views to measure (benchmark, rolled, off-axis)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--threads", args->threads, "the 'all threads' column (0 = all cores)")->capture_default_str();
    args->lens.add_to(*cmd);
    args->method_flags.add_to(*cmd);
    cmd->add_flag("--gathers", args->gathers,
                  "rt, sw: --windows 0 (gathers only, and sw's general warp), to see what windows gain");
    cmd->add_option("--scale", args->gl.scale, "gl: shrink the data sets' node counts and UV sizes")
        ->capture_default_str();
    cmd->add_option("--views", args->gl.views, "gl: cameras of the replayed path")->capture_default_str();
    cmd->add_option("--size", args->gl.size, "gl, mpi: window (image) side in pixels")->capture_default_str();
    cmd->add_option("--pipes", args->gl.pipes, "gl: pipe counts (rows)")->delimiter(',')->capture_default_str();
    cmd->add_option("--cache-mb", args->gl.cache_mb, "gl: texture cache per pipe, MiB")->capture_default_str();
    cmd->add_option("--tiles", args->gl.tiles, "gl --light-field: tile counts")->delimiter(',')->capture_default_str();
    cmd->add_option("--texture-filter", args->gl.texture_filters,
                    "gl --light-field: texture-filter values (0 = rt's exact fragment, 1 = the texture unit filters)")
        ->delimiter(',')
        ->check(CLI::IsMember({0, 1}))
        ->capture_default_str();
    cmd->add_option("--path", args->gl.path_file, "gl --light-field: camera path JSON to replay");
    cmd->add_option("--camera", args->gl.camera_file, "gl --light-field: camera JSON, rendered --frames times")
        ->check(CLI::ExistingFile);
    cmd->add_option("--method", args->method, "mpi: the method each rank runs (rt, sw, gl)")->capture_default_str();
    cmd->callback([args] { run_bench(*args); });
}

} // namespace lumigraph::cli

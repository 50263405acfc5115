// SPDX-License-Identifier: MIT
// `lumigraph bench mpi`: distributed frames over the benchmark view, and compositing alone.
#include "mpi_bench_command.h"
#include "mpi_job.h"

#include "lumigraph_commit.h"
#include "option_values.h"

#include "lumigraph/analysis/frame_benchmark.h"
#include "lumigraph/core/error.h"
#include "lumigraph/distributed/distributed_renderer.h"
#include "lumigraph/distributed/sum_compositor.h"
#include "lumigraph/io/container.h"
#include "lumigraph/render/renderer_registry.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sys/resource.h>
#include <unistd.h>

namespace lumigraph::cli {
namespace {

/// Largest resident set of this process so far, MiB.
double max_rss_mib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

} // namespace

void run_mpi_bench(const MpiBenchArgs& a) {
    run_mpi_job([&](const MpiWorld& world) {
        const bool root = world.rank() == 0;
        {
            const Basis basis = basis_option(a.basis);
            if (a.frames < 1 || a.frames > 100000) fail("--frames {} is outside 1..100000", a.frames);
            if (a.size < 1 || a.size > max_image_side) fail("--size {} is outside 1..{}", a.size, max_image_side);
            WorkerPool pool(threads_option(a.threads));
            std::string path = a.light_field;
            std::string made;
            world.agree_on([&] {
                if (!path.empty() || !root) return;
                made = (std::filesystem::temp_directory_path() / fmt::format("lumigraph-bench-mpi-{}.h5", getpid()))
                           .string();
                write_light_field(made, synthesize_light_field(*make_scene("plane"),
                                                               {benchmark_slab_geometry(32, 32, 256, 256)}, pool));
            });
            if (path.empty()) {
                world.broadcast(made, 0);
                path = made;
            }
            RenderOptions options;
            options.basis = basis;
            double total_ms = 0;
            std::vector<double> frame_ms, render_ms, render_cpu_ms, composite_ms, gather_ms, finish_ms;
            std::uint64_t bytes = 0;
            std::size_t share = 0, total = 0;
            {
                DistributedRenderer renderer(world, path, a.method, options, pool);
                share = renderer.share_samples();
                total = renderer.total_samples();
                const Camera camera = benchmark_camera(a.size, a.size);
                Image frame;
                renderer.render(camera, frame); // warm-up
                for (int i = 0; i < a.frames; ++i) {
                    const DistributedFrame f = renderer.render(camera, frame);
                    frame_ms.push_back(f.stats.milliseconds);
                    render_ms.push_back(f.stats.counters.get("render_ms_max"));
                    render_cpu_ms.push_back(f.stats.counters.get("render_cpu_ms_max"));
                    composite_ms.push_back(f.composite.reduce_ms + f.composite.resolve_ms);
                    gather_ms.push_back(f.composite.gather_ms);
                    finish_ms.push_back(f.finish_ms);
                    bytes = f.composite.bytes_sent;
                    total_ms += f.stats.milliseconds;
                }
            }
            if (!made.empty() && root) std::filesystem::remove(made);

            // Compositing alone: a 1024^2 frame of rt's sums (2 words and a coverage byte a pixel).
            SumImage sums = SumImage::zeros(SumForm::q15, 2, 1024, 1024, Rgba8{0, 0, 0, 0}, true);
            for (std::size_t n = 0; n < sums.words.size(); ++n)
                sums.words[n] = std::uint32_t(n * 2654435761u) & 0x00FF00FFu;
            for (std::size_t n = 0; n < sums.coverage.size(); ++n) sums.coverage[n] = std::uint8_t(n % 7 != 0);
            std::vector<double> alone;
            Image composited;
            SumCompositor compositor;
            SumImage summed = sums;
            for (int i = 0; i < 21; ++i) {
                std::copy(sums.words.begin(), sums.words.end(), summed.words.begin()); // composite sums in place
                world.barrier();
                const CompositeTimes t = compositor.composite(world, summed, composited);
                const double most = world.max_on_root(t.reduce_ms + t.resolve_ms + t.gather_ms);
                if (i > 0) alone.push_back(most);
            }
            const double rss_max = world.max_on_root(max_rss_mib());
            if (!root) return;
            const double fps = total_ms > 0 ? 1000.0 * a.frames / total_ms : 0;
            if (a.json) {
                nlohmann::json j{{"ranks", world.size()},
                                 {"threads_per_rank", pool.thread_count()},
                                 {"method", a.method},
                                 {"basis", basis_name(basis)},
                                 {"size", a.size},
                                 {"frames", a.frames},
                                 {"fps", fps},
                                 {"frame_ms_median", median(frame_ms)},
                                 {"render_ms_median", median(render_ms)},
                                 {"render_cpu_ms_median", median(render_cpu_ms)},
                                 {"composite_ms_median", median(composite_ms)},
                                 {"gather_ms_median", median(gather_ms)},
                                 {"finish_ms_median", median(finish_ms)},
                                 {"rank0_bytes_sent", bytes},
                                 {"share_samples", share},
                                 {"total_samples", total},
                                 {"max_rss_mib", rss_max},
                                 {"composite_1024_ms_median", median(alone)},
                                 {"commit", LUMIGRAPH_COMMIT},
                                 {"machine", cpu_model()}};
                fmt::print("{}\n", j.dump(1));
                return;
            }
            fmt::print("machine: {}; commit {}\n", machine_description(), LUMIGRAPH_COMMIT);
            fmt::print("{} {} {}^2 on {} rank{} x {} thread{}: {:.2f} frames/s (median frame {:.2f} ms)\n", a.method,
                       basis_name(basis), a.size, world.size(), world.size() == 1 ? "" : "s", pool.thread_count(),
                       pool.thread_count() == 1 ? "" : "s", fps, median(frame_ms));
            fmt::print("  per frame (medians): render {:.2f} ms ({:.2f} ms of CPU; slowest rank), composite {:.2f} ms, "
                       "gather {:.2f} ms, finish {:.2f} ms; rank 0 sent {:.2f} MB\n",
                       median(render_ms), median(render_cpu_ms), median(composite_ms), median(gather_ms),
                       median(finish_ms), double(bytes) / 1e6);
            fmt::print("  rank 0 holds {:.1f}% of the samples; largest resident set of any rank {:.1f} MiB\n",
                       total ? 100.0 * double(share) / double(total) : 0.0, rss_max);
            fmt::print("  compositing alone, 1024^2 rt sums (8 MB and 1 MB of coverage, 8 MB reduced) across {} ranks: "
                       "median {:.2f} ms "
                       "(slowest rank)\n",
                       world.size(), median(alone));
        }
    });
}

} // namespace lumigraph::cli

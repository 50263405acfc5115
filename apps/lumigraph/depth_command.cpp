// SPDX-License-Identifier: MIT
// `lumigraph depth FILE [-o OUT]`: estimate every node's depth map from the light field itself and store it.
#include "commands.h"
#include "option_values.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/core/progress_bar.h"
#include "lumigraph/depth/plane_sweep_depth.h"
#include "lumigraph/io/container.h"

#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <string>

namespace lumigraph::cli {
namespace {

struct DepthOptions {
    std::string input;
    std::string output; ///< empty: replace the input (atomically)
    PlaneSweepOptions sweep;
    int threads = 0;
};

void run_depth(const DepthOptions& o) {
    const std::string output = o.output.empty() ? o.input : o.output;
    check_outputs({output}, o.output.empty() ? std::vector<std::string>{} : std::vector<std::string>{o.input});
    const LightField light_field = read_light_field(o.input, o.threads);
    WorkerPool pool(threads_option(o.threads));
    const auto start = std::chrono::steady_clock::now();
    LightField with_depth;
    {
        ProgressBar bar("depth " + o.input);
        try {
            with_depth = with_estimated_depth(light_field, o.sweep, pool, [&](double f) { bar.update(f); });
        } catch (const Interrupted&) {
            throw;
        } catch (const Error& e) {
            fail("{}: {}", o.input, e.what());
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::size_t nodes = 0;
    for (const Slab& s : light_field.slabs()) nodes += std::size_t(s.geometry().ns) * s.geometry().nt;
    fmt::print("estimated depth of {} node images by plane sweep (disparity {} .. {} step {}, window {}) in {:.2f} s "
               "({} threads)\n",
               nodes, o.sweep.min_disparity, o.sweep.max_disparity, o.sweep.step, o.sweep.window, seconds,
               pool.thread_count());
    write_light_field(output, with_depth);
    fmt::print("wrote {} (samples and depth maps)\n", output);
}

} // namespace

void add_depth_command(CLI::App& app) {
    auto o = std::make_shared<DepthOptions>();
    CLI::App* cmd = app.add_subcommand(
        "depth", "estimate per-node depth maps from the light field (plane sweep over photo-consistency)");
    cmd->add_option("file", o->input, "light field container (.h5)")->required();
    cmd->add_option("-o,--output", o->output, "output container (default: replace FILE atomically)");
    cmd->add_option("--min-disparity", o->sweep.min_disparity,
                    "nearest-to-UV-plane end of the sweep: UV samples of shift between neighbouring nodes (negative: "
                    "behind the UV plane)")
        ->capture_default_str();
    cmd->add_option("--max-disparity", o->sweep.max_disparity, "other end of the sweep (positive: towards the nodes)")
        ->capture_default_str();
    cmd->add_option("--step", o->sweep.step, "disparity step between swept planes")->capture_default_str();
    cmd->add_option("--window", o->sweep.window, "side of the matching window in samples (odd)")->capture_default_str();
    cmd->add_option("--threads", o->threads, "worker threads (0 = all hardware threads)")->capture_default_str();
    cmd->callback([o] { run_depth(*o); });
}

} // namespace lumigraph::cli

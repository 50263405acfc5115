// SPDX-License-Identifier: MIT
// `lumigraph depth FILE [-o OUT] [--hci-truth FOLDER]`: estimate every node's depth map from the light field itself and
// store it; for an HCI benchmark light field, score the centre view against the benchmark's ground truth.
#include "commands.h"
#include "option_values.h"

#include "lumigraph/analysis/disparity_scores.h"
#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/core/progress_bar.h"
#include "lumigraph/depth/plane_sweep_depth.h"
#include "lumigraph/io/container.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace lumigraph::cli {
namespace {

struct DepthOptions {
    std::string input;
    std::string output; ///< empty: replace the input (atomically)
    PlaneSweepOptions sweep;
    int threads = 0;
    std::string hci_truth; ///< the HCI benchmark folder (parameters.cfg, gt_disp_lowres.pfm); empty: no scores
};

/// What --hci-truth scores against, read before the sweep so a bad folder fails at once.
struct HciTruth {
    HciParameters parameters;
    FloatImage disparity;
    std::string pfm;
};

HciTruth read_hci_truth(const std::string& folder) {
    namespace fs = std::filesystem;
    HciTruth t;
    t.parameters = read_hci_parameters((fs::path(folder) / "parameters.cfg").string());
    t.pfm = (fs::path(folder) / "gt_disp_lowres.pfm").string();
    t.disparity = read_pfm(t.pfm);
    if (t.disparity.width != t.parameters.resolution_x || t.disparity.height != t.parameters.resolution_y)
        fail("{}: ground truth is {}x{} but parameters.cfg describes {}x{} images", t.pfm, t.disparity.width,
             t.disparity.height, t.parameters.resolution_x, t.parameters.resolution_y);
    return t;
}

void run_depth(const DepthOptions& o) {
    const std::string output = o.output.empty() ? o.input : o.output;
    check_outputs({output}, o.output.empty() ? std::vector<std::string>{} : std::vector<std::string>{o.input});
    const LightField light_field = read_light_field(o.input, o.threads);
    std::optional<HciTruth> truth;
    if (!o.hci_truth.empty()) {
        truth = read_hci_truth(o.hci_truth);
        if (light_field.slab_count() != 1)
            fail("{}: {} slabs; an HCI benchmark light field is one slab (--hci-truth)", o.input,
                 light_field.slab_count());
        check_hci_slab(light_field.slab(0).geometry(), truth->parameters, o.input);
    }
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
    fmt::print("estimated depth of {} node images by plane sweep ({}) in {:.2f} s ({} threads)\n", nodes,
               describe(o.sweep), seconds, pool.thread_count());
    write_light_field(output, with_depth);
    fmt::print("wrote {} (samples and depth maps)\n", output);
    if (truth) {
        const SlabGeometry& g = with_depth.slab(0).geometry();
        const DisparityScores s =
            score_disparity(hci_centre_disparity(with_depth.slab(0), truth->parameters, o.input), truth->disparity);
        fmt::print("centre view (node {},{}) against {} ({}-pixel border ignored, {} pixels): MSE x100 {:.3f}, "
                   "BadPix({}) {:.2f} %{}\n",
                   g.ns / 2, g.nt / 2, truth->pfm, hci_border_pixels, s.pixels, s.mse_x100, hci_badpix_threshold,
                   s.badpix_percent, s.unknown ? fmt::format(" ({} pixels without an estimate)", s.unknown) : "");
    }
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
    cmd->add_option(
           "--baselines", o->sweep.baselines,
           "1: match each node's grid neighbours; 2: also the nodes beyond them (longer baselines, twice the time)")
        ->capture_default_str();
    cmd->add_option("--shift-radius", o->sweep.shift_radius,
                    "0: each sample's own window; r: the best window within r samples (shiftable windows: sharper "
                    "depth edges on clean images, noisier on noisy ones)")
        ->capture_default_str();
    cmd->add_option("--truncate", o->sweep.truncation,
                    "0: each sample's whole difference; T: at most T (8-bit levels summed over RGB) before the window "
                    "sums it (robust to occlusion on clean images, worse on noisy ones; HCI: 30 with --window 3)")
        ->capture_default_str();
    cmd->add_option("--threads", o->threads, "worker threads (0 = all hardware threads)")->capture_default_str();
    cmd->add_option("--hci-truth", o->hci_truth,
                    "HCI benchmark folder (parameters.cfg, gt_disp_lowres.pfm): score the centre view's estimate "
                    "with the benchmark's MSE x100 and BadPix(0.07)");
    cmd->callback([o] { run_depth(*o); });
}

} // namespace lumigraph::cli

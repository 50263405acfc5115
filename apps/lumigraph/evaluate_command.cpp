// SPDX-License-Identifier: MIT
// `lumigraph evaluate SRC --hold-out odd [--method M] [--basis B] [--json]`: quality on held-out real views.
#include "commands.h"
#include "option_values.h"

#include "lumigraph/analysis/held_out_evaluation.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/core/progress_bar.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/import/light_field_import.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace lumigraph::cli {
namespace {

struct EvaluateArgs {
    std::string source;
    std::string hold_out = "odd";
    std::string method = "rt";
    std::string basis = "bilinear";
    ImportOptions options;
    int threads = 0;
    bool json = false;
    std::string depth = "none";
    int depth_vote = auto_depth_vote_radius;
    std::string baseline = "nearest";
    PlaneSweepOptions sweep;
};

nlohmann::json number(double v) {
    return std::isinf(v) ? nlohmann::json("inf") : nlohmann::json(v);
}

void run_evaluate(const EvaluateArgs& a) {
    const Basis basis = basis_option(a.basis);
    if (a.depth != "none" && a.depth != "estimate") fail("--depth '{}' is not one of: none, estimate", a.depth);
    if (a.baseline != "nearest") fail("--baseline '{}' is not one of: nearest", a.baseline);
    depth_vote_option(a.depth_vote); // before any depth is estimated
    // (What the estimated depth maps' vote reaches: auto resolves by their origin.)
    const int vote =
        a.depth_vote != auto_depth_vote_radius ? a.depth_vote : depth_vote_radius_for(DepthOrigin::estimated);
    std::optional<PlaneSweepOptions> estimate;
    if (a.depth == "estimate") estimate = a.sweep;
    WorkerPool pool(threads_option(a.threads));
    // A folder is imported in memory; a file is read as a container
    LightField lf;
    if (std::filesystem::is_directory(a.source)) {
        ProgressBar bar("import " + a.source);
        lf = import_light_field(a.source, a.options, pool, [&](double f) { bar.update(f); }).light_field;
    } else {
        lf = read_light_field(a.source);
    }
    HeldOutReport r;
    {
        ProgressBar bar("evaluate");
        try {
            r = evaluate_held_out(
                lf, a.method, basis, pool, [&](double f) { bar.update(f); }, estimate, a.depth_vote);
        } catch (const Interrupted&) {
            throw;
        } catch (const Error& e) { // the library's message names no file
            fail("{}: {}", a.source, e.what());
        }
    }
    if (a.json) {
        nlohmann::json views = nlohmann::json::array();
        for (const HeldOutView& v : r.views)
            views.push_back({{"i", v.i},
                             {"k", v.k},
                             {"psnr", number(v.psnr)},
                             {"ssim", v.ssim},
                             {"baseline_i", v.baseline_i},
                             {"baseline_k", v.baseline_k},
                             {"baseline_psnr", number(v.baseline_psnr)},
                             {"baseline_ssim", v.baseline_ssim}});
        const nlohmann::json j{{"method", r.method},
                               {"basis", basis_name(r.basis)},
                               {"kept_grid", {r.kept_ns, r.kept_nt}},
                               {"mean_psnr", number(r.mean_psnr)},
                               {"worst_psnr", number(r.worst_psnr)},
                               {"mean_ssim", r.mean_ssim},
                               {"baseline_mean_psnr", number(r.baseline_mean_psnr)},
                               {"baseline_worst_psnr", number(r.baseline_worst_psnr)},
                               {"baseline_mean_ssim", r.baseline_mean_ssim},
                               {"depth", a.depth},
                               {"depth_vote", vote},
                               {"depth_seconds", r.depth_seconds},
                               {"seconds", r.seconds},
                               {"views", views}};
        fmt::print("{}\n", j.dump());
        return;
    }
    for (const HeldOutView& v : r.views)
        fmt::print("node ({:2}, {:2}): PSNR {:6.2f} dB SSIM {:.4f} | nearest kept ({:2}, {:2}) PSNR {:6.2f} dB SSIM "
                   "{:.4f}\n",
                   v.i, v.k, v.psnr, v.ssim, v.baseline_i, v.baseline_k, v.baseline_psnr, v.baseline_ssim);
    fmt::print("{} {}: {} held-out views from a {}x{} kept grid in {:.2f} s\n", r.method, basis_name(r.basis),
               r.views.size(), r.kept_ns, r.kept_nt, r.seconds);
    if (r.estimated_depth)
        fmt::print("depth:             estimated from the kept views by plane sweep in {:.2f} s ({}); vote radius {}\n",
                   r.depth_seconds, describe(a.sweep), vote);
    fmt::print("reconstruction:    mean PSNR {:.2f} dB (worst {:.2f}), mean SSIM {:.4f}\n", r.mean_psnr, r.worst_psnr,
               r.mean_ssim);
    fmt::print("nearest kept view: mean PSNR {:.2f} dB (worst {:.2f}), mean SSIM {:.4f}\n", r.baseline_mean_psnr,
               r.baseline_worst_psnr, r.baseline_mean_ssim);
}

} // namespace

void add_evaluate_command(CLI::App& app) {
    auto args = std::make_shared<EvaluateArgs>();
    CLI::App* cmd = app.add_subcommand(
        "evaluate", "reconstruct held-out camera views of a real light field and score them (PSNR, SSIM)");
    cmd->add_option("source", args->source, "source folder (imported in memory) or light field container")->required();
    cmd->add_option("--hold-out", args->hold_out, "odd: keep even (row, column), reconstruct the others")
        ->check(CLI::IsMember({"odd"}))
        ->capture_default_str();
    cmd->add_option("--method", args->method, "reconstruction method (rt, sw, gl where built)")->capture_default_str();
    cmd->add_option("--basis", args->basis, "ST basis: " + basis_names())->capture_default_str();
    cmd->add_option("--format", args->options.format, "source format: auto, stanford, hci or grid")
        ->check(CLI::IsMember({"auto", "stanford", "hci", "grid"}))
        ->capture_default_str();
    cmd->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
    cmd->add_option("--depth", args->depth,
                    "none, or estimate: depth maps estimated from the kept views only, rendered with --depth stored")
        ->capture_default_str();
    cmd->add_option("--min-disparity", args->sweep.min_disparity,
                    "--depth estimate: sweep start, UV samples of shift between neighbouring kept nodes")
        ->capture_default_str();
    cmd->add_option("--max-disparity", args->sweep.max_disparity, "--depth estimate: sweep end")->capture_default_str();
    cmd->add_option("--depth-step", args->sweep.step, "--depth estimate: disparity step")->capture_default_str();
    cmd->add_option("--depth-window", args->sweep.window, "--depth estimate: matching window side (odd)")
        ->capture_default_str();
    cmd->add_option("--depth-baselines", args->sweep.baselines,
                    "--depth estimate: 1 or 2 (lumigraph depth --baselines)")
        ->capture_default_str();
    cmd->add_option("--depth-shift-radius", args->sweep.shift_radius,
                    "--depth estimate: shiftable windows (lumigraph depth --shift-radius)")
        ->capture_default_str();
    cmd->add_option("--depth-vote", args->depth_vote,
                    fmt::format("--depth estimate: nodes within this many ST spacings vote on each ray's surface "
                                "(1..{}; 0 = {}, the radius for estimated depth maps; docs/depth.md)",
                                max_depth_vote_radius, depth_vote_radius_for(DepthOrigin::estimated)))
        ->capture_default_str();
    cmd->add_option("--depth-truncate", args->sweep.truncation,
                    "--depth estimate: truncated costs (lumigraph depth --truncate)")
        ->capture_default_str();
    cmd->add_option("--baseline", args->baseline,
                    "nearest: also score the kept view nearest each held-out one by ST position, unchanged")
        ->capture_default_str();
    cmd->add_flag("--json", args->json,
                  "print one JSON object: mean_psnr, worst_psnr, mean_ssim, baseline_mean_psnr, views, ...");
    cmd->callback([args] { run_evaluate(*args); });
}

} // namespace lumigraph::cli

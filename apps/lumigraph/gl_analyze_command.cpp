// SPDX-License-Identifier: MIT
// `lumigraph analyze FILE --path P.json [--basis B] [--tiles T] [--pipes P] [--cache-mb M] [--stats OUT.json]`:
// the `gl` method's tile access pattern along a camera path, computed without GL (paper tables 4 and 5).
#include "commands.h"
#include "option_values.h"

#include "lumigraph/analysis/decode_rate.h"
#include "lumigraph/analysis/frame_stats_json.h"
#include "lumigraph/analysis/tile_access.h"
#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/parallel/worker_pool.h"

#include <fmt/core.h>

#include <algorithm>
#include <memory>

namespace lumigraph::cli {
namespace {

struct AnalyzeArgs {
    std::string input, path_file, stats_file;
    std::string basis = "bilinear";
    double fps = 30;
    int threads = 0;
    bool no_decode_rates = false;
    MethodSpec gl{"gl", "", GlOptions::specs(), {}, {}};
    MethodFlags gl_flags{{gl}};
};

void run_analyze(const AnalyzeArgs& a) {
    const Basis basis = basis_option(a.basis);
    if (!(a.fps > 0) || a.fps > 1e6) fail("--fps {} is outside (0, 1e6]", a.fps);
    const GlOptions gl = GlOptions::from(a.gl_flags.values_for(a.gl));
    check_outputs({a.stats_file}, {a.input, a.path_file});
    const std::vector<Camera> cameras = read_camera_path_file(a.path_file);
    const ContainerInfo info = read_container_info(a.input);
    const std::vector<TexelStats> texels = analyze_tile_access(info.slabs, cameras, basis, gl);
    if (!a.stats_file.empty()) {
        // Planned frames, not rendered ones: no time, no pixels, only the texel counters.
        std::vector<FrameStats> frames(texels.size());
        for (std::size_t n = 0; n < texels.size(); ++n) texels[n].add_to(frames[n].counters);
        write_frame_stats_file(a.stats_file, frames);
    }
    const TexelStats m = mean_texel_stats(texels);
    fmt::print("{}: {} slab{}, {} cameras, {} basis, {} tile{} per side, {} pipe{}, {} MiB cache per pipe\n", a.input,
               info.slabs.size(), info.slabs.size() == 1 ? "" : "s", cameras.size(), basis_name(basis), gl.tiles,
               gl.tiles == 1 ? "" : "s", gl.pipes, gl.pipes == 1 ? "" : "s", gl.cache_mb);
    fmt::print("mean megatexels per frame: used {:.3f}  bound {:.3f}  new {:.3f}  old {:.3f}  uploaded {:.3f}\n",
               m.used, m.bound, m.added, m.dropped, m.uploaded);

    // The paper's question: the decode rate a codec must sustain for --fps, next to what it sustains here.
    const std::vector<double> bands = rt_new_band_megatexels(info.slabs, cameras, basis);
    // After the first frame, which fills every cache.
    const TexelStats later = mean_texel_stats(texels, texels.size() > 1 ? 1 : 0);
    double peak_new = 0, peak_uploaded = 0, band_mean = 0, band_peak = 0;
    for (std::size_t n = texels.size() > 1 ? 1 : 0; n < texels.size(); ++n) {
        peak_new = std::max(peak_new, texels[n].added);
        peak_uploaded = std::max(peak_uploaded, texels[n].uploaded);
        band_peak = std::max(band_peak, bands[n]);
        band_mean += bands[n] / double(texels.size() > 1 ? texels.size() - 1 : 1);
    }
    fmt::print("decode demand at {:g} frames/s after the first frame (Mtexel/s, mean / peak frame): gl new tiles "
               "{:.1f} / {:.1f}, gl uploads {:.1f} / {:.1f}, rt bands never read before {:.1f} / {:.1f}\n",
               a.fps, later.added * a.fps, peak_new * a.fps, later.uploaded * a.fps, peak_uploaded * a.fps,
               band_mean * a.fps, band_peak * a.fps);
    if (a.no_decode_rates) return;
    WorkerPool pool(threads_option(a.threads));
    for (const CodecDecodeRate& r : measure_decode_rates(pool))
        fmt::print("  {:4} decodes {:.1f} Mtexel/s here ({} thread{}): {:.1f}x the mean gl upload demand, {:.1f}x the "
                   "peak; {:.1f}x rt's peak new bands\n",
                   r.codec, r.mtexels_per_s, pool.thread_count(), pool.thread_count() == 1 ? "" : "s",
                   later.uploaded > 0 ? r.mtexels_per_s / (later.uploaded * a.fps) : 0.0,
                   peak_uploaded > 0 ? r.mtexels_per_s / (peak_uploaded * a.fps) : 0.0,
                   band_peak > 0 ? r.mtexels_per_s / (band_peak * a.fps) : 0.0);
}

} // namespace

void add_analyze_command(CLI::App& app) {
    auto args = std::make_shared<AnalyzeArgs>();
    CLI::App* cmd = app.add_subcommand("analyze", "tile access statistics of the gl method along a camera path, no GL");
    cmd->add_option("file", args->input, "light field container (.h5); only its geometry is read")->required();
    cmd->add_option("--path", args->path_file, "camera path JSON")->required();
    cmd->add_option("--basis", args->basis, "ST basis")->capture_default_str();
    args->gl_flags.add_to(*cmd);
    cmd->add_option("--stats", args->stats_file, "write per-frame statistics to this JSON file");
    cmd->add_option("--fps", args->fps, "target frame rate for the decode demand")->capture_default_str();
    cmd->add_option("--threads", args->threads, "threads measuring each codec's decode rate (0 = all cores)")
        ->capture_default_str();
    cmd->add_flag("--no-decode-rates", args->no_decode_rates, "skip measuring the codecs' decode rates (a second)");
    cmd->callback([args] { run_analyze(*args); });
}

} // namespace lumigraph::cli

// SPDX-License-Identifier: MIT
// `lumigraph analyze FILE --path P.json [--basis B] [--tiles T] [--pipes P] [--cache-mb M] [--stats OUT.json]`:
// the `gl` method's tile access pattern along a camera path, computed without GL (paper tables 4 and 5).
#include "commands.h"
#include "option_values.h"

#include "lumigraph/analysis/frame_stats_json.h"
#include "lumigraph/analysis/tile_access.h"
#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"

#include <fmt/core.h>

#include <memory>

namespace lumigraph::cli {
namespace {

struct AnalyzeArgs {
    std::string input, path_file, stats_file;
    std::string basis = "bilinear";
    MethodSpec gl{"gl", "", GlOptions::specs(), {}, {}};
    MethodFlags gl_flags{{gl}};
};

void run_analyze(const AnalyzeArgs& a) {
    const Basis basis = basis_option(a.basis);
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
    cmd->callback([args] { run_analyze(*args); });
}

} // namespace lumigraph::cli

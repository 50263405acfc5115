// SPDX-License-Identifier: MIT
// `lumigraph analyze FILE --path P.json [--basis B] [--tiles T] [--pipes P] [--cache-mb M] [--stats OUT.json]`:
// the `gl` method's tile access pattern along a camera path, computed without GL (paper tables 4 and 5).
#include "commands.h"

#include "lumigraph/core/atomic_file.h"

#include "lumigraph/analysis/tile_cache.h"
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
    GlOptions gl;
};

void run_analyze(const AnalyzeArgs& a) {
    const auto basis = parse_basis(a.basis);
    if (!basis) fail("--basis '{}' is not one of: constant, linear, bilinear, cubic", a.basis);
    validate_gl_options(a.gl);
    check_outputs({a.stats_file}, {a.input, a.path_file});
    const std::vector<Camera> cameras = read_camera_path_file(a.path_file);
    const ContainerInfo info = read_container_info(a.input);
    const std::vector<TexelStats> texels = analyze_tile_access(info.slabs, cameras, *basis, a.gl);
    if (!a.stats_file.empty()) {
        std::vector<FrameStats> frames(texels.size());
        for (std::size_t n = 0; n < texels.size(); ++n) {
            frames[n].has_texels = true;
            frames[n].texels = texels[n];
        }
        write_frame_stats_file(a.stats_file, frames);
    }
    const TexelStats m = mean_texel_stats(texels);
    fmt::print("{}: {} slab{}, {} cameras, {} basis, {} tile{} per side, {} pipe{}, {} MiB cache per pipe\n", a.input,
               info.slabs.size(), info.slabs.size() == 1 ? "" : "s", cameras.size(), basis_name(*basis), a.gl.tiles,
               a.gl.tiles == 1 ? "" : "s", a.gl.pipes, a.gl.pipes == 1 ? "" : "s", a.gl.cache_mb);
    fmt::print("mean megatexels per frame: used {:.3f}  bound {:.3f}  new {:.3f}  old {:.3f}  uploaded {:.3f}\n", m.used,
               m.bound, m.added, m.dropped, m.uploaded);
}

} // namespace

void add_analyze_command(CLI::App& app) {
    auto args = std::make_shared<AnalyzeArgs>();
    CLI::App* cmd = app.add_subcommand("analyze", "tile access statistics of the gl method along a camera path, no GL");
    cmd->add_option("file", args->input, "light field container (.h5); only its geometry is read")->required();
    cmd->add_option("--path", args->path_file, "camera path JSON")->required();
    cmd->add_option("--basis", args->basis, "ST basis")->capture_default_str();
    cmd->add_option("--tiles", args->gl.tiles, "UV tiles per node image side")->capture_default_str();
    cmd->add_option("--pipes", args->gl.pipes, "pipes (each its Hilbert share of nodes and cache)")->capture_default_str();
    cmd->add_option("--cache-mb", args->gl.cache_mb, "texture cache budget per pipe, MiB")->capture_default_str();
    cmd->add_option("--max-textures", args->gl.max_texture_objects, "texture objects per pipe, at most")
        ->capture_default_str();
    cmd->add_option("--stats", args->stats_file, "write per-frame statistics to this JSON file");
    cmd->callback([args] { run_analyze(*args); });
}

} // namespace lumigraph::cli

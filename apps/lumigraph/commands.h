// SPDX-License-Identifier: MIT
// The CLI's subcommands, one file each; each adds itself to the app and runs from its callback.
#pragma once

#include <CLI/CLI.hpp>

namespace lumigraph::cli {

void add_bench_command(CLI::App& app);
void add_montage_command(CLI::App& app);
void add_path_command(CLI::App& app);
void add_render_command(CLI::App& app);

/// `synth --scene NAME --st NSxNT --uv NUxNV [--slabs K] [--threads N] -o FILE`: ray-trace a light field.
void add_synth_command(CLI::App& app);
/// `depth`: per-node depth maps estimated from the light field (plane sweep).
void add_depth_command(CLI::App& app);
/// `truth --scene NAME <camera options> [--threads N] -o OUT.png`: ray-trace the ground-truth view.
void add_truth_command(CLI::App& app);
/// `compare A B [--json]`: PSNR and SSIM between two images.
void add_compare_command(CLI::App& app);
/// `lumigraph info FILE [--json]`: a container's schema version, slab geometry and sizes.
void add_info_command(CLI::App& app);
/// `compress IN -o OUT --codec vq|bc1 [codec options]`: the samples in a compressed form (docs/container.md).
void add_compress_command(CLI::App& app);
/// `decompress IN -o OUT`: a compressed container's decoded samples as a raw one.
void add_decompress_command(CLI::App& app);
/// `import SRC -o FILE [--format auto|stanford|hci|grid]`: a folder of rectified camera-grid views -> container.
void add_import_command(CLI::App& app);
/// `evaluate SRC --hold-out odd [--method M] [--basis B] [--json]`: held-out view quality on real data.
void add_evaluate_command(CLI::App& app);

/// `gl-info [--json]`: the headless OpenGL context's vendor, renderer, version and limits.
void add_gl_info_command(CLI::App& app);
/// `analyze FILE --path P.json [--tiles T] [--pipes P] ...`: the gl method's tile statistics without GL.
void add_analyze_command(CLI::App& app);

#ifdef LUMIGRAPH_HAVE_VIEWER
/// `view FILE [--method M] [--basis B] [--size WxH] ... [--replay P.json --screenshot-dir DIR]`: the viewer window.
void add_view_command(CLI::App& app);
#endif

} // namespace lumigraph::cli

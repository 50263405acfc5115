// SPDX-License-Identifier: MIT
// `lumigraph import SRC -o FILE [--format auto|stanford|hci|grid]`: a folder of rectified views -> container.
#include "commands.h"
#include "option_values.h"

#include "lumigraph/core/atomic_file.h"

#include "lumigraph/core/error.h"
#include "lumigraph/core/progress_bar.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/import/light_field_import.h"

#include <fmt/format.h>

#include <cmath>

#include <chrono>
#include <memory>
#include <string>

namespace lumigraph::cli {
namespace {

struct ImportArgs {
    std::string source;
    std::string output;
    ImportOptions options;
    int threads = 0;
};

void run_import(const ImportArgs& a) {
    const StanfordOptions& st = a.options.stanford;
    if (!(st.fov_deg >= min_fov_deg && st.fov_deg < 180))
        fail("--fov {} is outside [{}, 180)", st.fov_deg, min_fov_deg);
    if (!std::isfinite(st.distance))
        fail("--distance {}: expected a finite distance (0 or less = 3x the grid width)", st.distance);
    check_outputs({a.output}, {a.source}); // before minutes of decoding
    WorkerPool pool(threads_option(a.threads));
    const auto start = std::chrono::steady_clock::now();
    ImportedLightField imported;
    {
        ProgressBar bar("import " + a.source);
        imported = import_light_field(a.source, a.options, pool, [&](double f) { bar.update(f); });
    }
    const double decode_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const CameraGrid& grid = imported.grid;
    const SlabGeometry& g = imported.light_field.slab(0).geometry();
    fmt::print("{} {}: {}x{} cameras of {}x{} pixels decoded in {:.2f} s on {} thread{}\n", grid.format, a.source, g.ns,
               g.nt, g.nu, g.nv, decode_s, pool.thread_count(), pool.thread_count() == 1 ? "" : "s");
    fmt::print(
        "ST [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] at z = {:.6g}; UV [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] at z = 0\n",
        g.st.x0, g.st.x1, g.st.y0, g.st.y1, g.st_z, g.uv.x0, g.uv.x1, g.uv.y0, g.uv.y1);
    if (grid.parallel_axes)
        fmt::print("parallel-axis views shifted onto the reference plane at focus distance {:.6g} ({}); UV = the "
                   "part every view sees\n",
                   g.st_z, grid.parallel_axes->focus_estimated ? "estimated: zero median disparity" : "given");
    if (grid.max_deviation_s > 0 || grid.max_deviation_t > 0)
        fmt::print("camera positions snapped to a regular grid: largest deviation {:.3f} (s) and {:.3f} (t) grid "
                   "steps, rms {:.3f}\n",
                   grid.max_deviation_s, grid.max_deviation_t, grid.rms_deviation);
    write_light_field(a.output, imported.light_field);
    const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("wrote {} ({} bytes of samples) in {:.2f} s in all\n", a.output, imported.light_field.sample_bytes(),
               total_s);
}

} // namespace

void add_import_command(CLI::App& app) {
    auto args = std::make_shared<ImportArgs>();
    CLI::App* cmd = app.add_subcommand("import", "import a folder of rectified camera-grid images as a light field");
    cmd->add_option("source", args->source, "folder: Stanford archive, HCI benchmark scene or grid.json folder")
        ->required();
    cmd->add_option("-o,--output", args->output, "output container file (.h5)")->required();
    cmd->add_option("--format", args->options.format, "auto, stanford, hci or grid")
        ->check(CLI::IsMember({"auto", "stanford", "hci", "grid"}))
        ->capture_default_str();
    cmd->add_option("--fov", args->options.stanford.fov_deg,
                    "stanford: nominal horizontal field of view of the images, degrees")
        ->capture_default_str();
    cmd->add_option("--distance", args->options.stanford.distance,
                    "stanford: camera plane -> reference plane distance in the names' units (0 = 3x grid width)")
        ->capture_default_str();
    cmd->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
    cmd->callback([args] { run_import(*args); });
}

} // namespace lumigraph::cli

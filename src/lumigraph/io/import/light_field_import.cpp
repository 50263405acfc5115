// SPDX-License-Identifier: MIT
// Format detection and dispatch for importers.
#include "lumigraph/io/import/light_field_import.h"

#include "lumigraph/core/error.h"
#include "lumigraph/io/import/grid_import.h"
#include "lumigraph/io/import/hci_import.h"

#include <filesystem>

namespace lumigraph {

std::string detect_import_format(const std::string& folder) {
    namespace fs = std::filesystem;
    if (!fs::exists(folder)) fail("{}: no such folder", folder);
    if (!fs::is_directory(folder)) fail("{}: not a folder (import reads a folder of images)", folder);
    if (fs::exists(fs::path(folder) / "parameters.cfg")) return "hci";
    if (fs::exists(fs::path(folder) / grid_description_name)) return "grid";
    bool any = false;
    for (const auto& entry : fs::directory_iterator(folder)) {
        any = true;
        const std::string name = entry.path().filename().string();
        if (name.starts_with("out_") && has_image_extension(name)) return "stanford";
    }
    if (!any) fail("{}: empty folder", folder);
    fail("{}: cannot tell the format: no parameters.cfg (hci), {} (grid) or out_RR_CC_Y_X images (stanford); "
         "name the format",
         folder, grid_description_name);
}

CameraGrid scan_import_source(const std::string& folder, const ImportOptions& options) {
    const std::string format = options.format == "auto" ? detect_import_format(folder) : options.format;
    if (format == "stanford") return scan_stanford(folder, options.stanford);
    if (format == "hci") return scan_hci(folder);
    if (format == "grid") return scan_grid(folder);
    fail("import format '{}': expected auto, stanford, hci or grid", options.format);
}

ImportedLightField import_light_field(const std::string& folder, const ImportOptions& options, WorkerPool& pool,
                                      const std::function<void(double)>& progress) {
    ImportedLightField out;
    out.grid = scan_import_source(folder, options);
    out.light_field = load_camera_grid(out.grid, pool, progress);
    if (out.grid.parallel_axes && out.grid.parallel_axes->focus_distance == 0) {
        out.grid.parallel_axes->focus_distance = out.light_field.slab(0).geometry().st_z;
        out.grid.parallel_axes->focus_estimated = true;
    }
    return out;
}

} // namespace lumigraph

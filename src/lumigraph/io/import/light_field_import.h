// SPDX-License-Identifier: MIT
// `lumigraph import`: a source folder (Stanford archive, HCI benchmark or generic grid) -> one-slab light field.
#pragma once

#include "lumigraph/io/import/camera_grid.h"
#include "lumigraph/io/import/stanford_import.h"

#include <string>

namespace lumigraph {

struct ImportOptions {
    std::string format = "auto"; ///< auto, stanford, hci or grid
    StanfordOptions stanford;
};

/// An imported light field and how its cameras map onto it.
struct ImportedLightField {
    CameraGrid grid; ///< the views, their nodes and measured positions (paths into the source)
    LightField light_field;
};

/// The format of `folder`: "hci" if it has parameters.cfg, "grid" if it has grid.json, "stanford" if it has out_*
/// images. Throws lumigraph::Error naming the folder if it is missing, empty or none of these.
std::string detect_import_format(const std::string& folder);

/// Scans the source (names, cfg or JSON) without decoding any image.
CameraGrid scan_import_source(const std::string& folder, const ImportOptions& options);

/// Scans and decodes the source on `pool`. Throws lumigraph::Error naming the offending file.
ImportedLightField import_light_field(const std::string& folder, const ImportOptions& options, WorkerPool& pool,
                                      const std::function<void(double fraction)>& progress = {});

} // namespace lumigraph

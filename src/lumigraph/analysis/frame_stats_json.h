// SPDX-License-Identifier: MIT
// Per-frame statistics as JSON, for any method: the common core and the method's own counters by name.
#pragma once

#include "lumigraph/render/renderer.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace lumigraph {

/// {"frames":[{"ms", "pixels", "covered", <each counter by name>}, ...]}; "pixels" and "covered" only for frames
/// that were rendered (pixels > 0: `lumigraph analyze` plans frames without rendering them).
nlohmann::json frame_stats_json(const std::vector<FrameStats>& frames);
/// Writes frame_stats_json(frames) to `path` atomically.
void write_frame_stats_file(const std::string& path, const std::vector<FrameStats>& frames);

} // namespace lumigraph

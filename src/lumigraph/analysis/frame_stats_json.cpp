// SPDX-License-Identifier: MIT
// Per-frame statistics as JSON.
#include "lumigraph/analysis/frame_stats_json.h"

#include "lumigraph/core/atomic_file.h"

#include <nlohmann/json.hpp>

namespace lumigraph {

nlohmann::json frame_stats_json(const std::vector<FrameStats>& frames) {
    nlohmann::json list = nlohmann::json::array();
    for (const FrameStats& f : frames) {
        nlohmann::json frame = {{"ms", f.milliseconds}};
        if (f.pixels > 0) {
            frame["pixels"] = f.pixels;
            frame["covered"] = f.covered;
        }
        for (const auto& [name, value] : f.counters.entries()) frame[name] = value;
        list.push_back(std::move(frame));
    }
    return {{"frames", list}};
}

void write_frame_stats_file(const std::string& path, const std::vector<FrameStats>& frames) {
    write_text_atomically(path, frame_stats_json(frames).dump(1) + "\n");
}

} // namespace lumigraph

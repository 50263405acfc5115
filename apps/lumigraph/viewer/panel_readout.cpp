// SPDX-License-Identifier: MIT
#include "viewer/panel_readout.h"

#include <nlohmann/json.hpp>

namespace lumigraph::viewer {

nlohmann::json readout_json(const PanelReadout& r) {
    nlohmann::json counters = nlohmann::json::object();
    for (const auto& [name, value] : r.counters) counters[name] = value;
    return {{"method", r.method},
            {"basis", r.basis},
            {"threads", r.threads},
            {"median_ms", r.rates.median_ms},
            {"worst_ms", r.rates.worst_ms},
            {"shown_per_s", r.rates.shown_per_s},
            {"rendered_per_s", r.rates.rendered_per_s},
            {"redraws_per_s", r.rates.redraws_per_s},
            {"width", r.frame_width},
            {"height", r.frame_height},
            {"divisor", r.divisor},
            {"counters", counters},
            {"eye", {r.eye.x, r.eye.y, r.eye.z}},
            {"look_at", {r.look_at.x, r.look_at.y, r.look_at.z}},
            {"overlay", r.overlay},
            {"focal_plane_z", r.focal_plane_z},
            {"aperture", r.aperture},
            {"depth", r.depth},
            {"input_to_photon_ms", r.last_input_to_photon_ms},
            {"gl", r.gl_version}};
}

} // namespace lumigraph::viewer

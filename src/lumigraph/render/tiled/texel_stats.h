// SPDX-License-Identifier: MIT
// Texture-cache statistics of one frame (paper tables 4 and 5), and how they travel as a frame's counters.
#pragma once

#include "lumigraph/render/renderer.h"

namespace lumigraph {

/// Texels per megatexel, the unit of the paper's tables: 2^20.
inline constexpr double texels_per_megatexel = 1024.0 * 1024.0;

/// Texture-cache statistics of one frame in megatexels. Tile texels exclude the tiles' one-texel filtering border;
/// uploaded counts what was actually sent, border included.
struct TexelStats {
    double used = 0;     ///< texels of the tiles drawn this frame
    double bound = 0;    ///< of those, already bound to a texture object when the frame started
    double added = 0;    ///< drawn this frame but not in the previous one (the paper's "new")
    double dropped = 0;  ///< drawn in the previous frame but not in this one (the paper's "old")
    double uploaded = 0; ///< texels uploaded to texture objects this frame
    /// MiB those uploads sent: 4 bytes a texel, or the S3TC blocks' 0.5 (BC1) or 1 (BC3) where gl sends those
    double uploaded_mib = 0;
    TexelStats& operator+=(const TexelStats& o) {
        used += o.used, bound += o.bound, added += o.added, dropped += o.dropped, uploaded += o.uploaded;
        uploaded_mib += o.uploaded_mib;
        return *this;
    }

    /// As a frame's counters: "used", "bound", "new", "old", "uploaded" (the paper's column names), "uploaded_mib".
    void add_to(FrameCounters& counters) const {
        counters.add("used", used);
        counters.add("bound", bound);
        counters.add("new", added);
        counters.add("old", dropped);
        counters.add("uploaded", uploaded);
        counters.add("uploaded_mib", uploaded_mib);
    }
    /// The statistics a frame's counters hold (zero where a method has none).
    static TexelStats from(const FrameCounters& c) {
        return {c.get("used"), c.get("bound"), c.get("new"), c.get("old"), c.get("uploaded"), c.get("uploaded_mib")};
    }
};

} // namespace lumigraph

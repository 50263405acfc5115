// SPDX-License-Identifier: MIT
// Quality on held-out views: keep the cameras of even row and column, reconstruct every other camera's view.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/depth/plane_sweep_depth.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/renderer.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lumigraph {

/// The slab of nodes with even i and even k (twice the spacing), its ST extent from node 0 to the last even node.
/// Throws lumigraph::Error if the light field is not one slab of at least 3x3 nodes.
LightField even_node_light_field(const LightField& light_field);

/// A film-plane camera at slab-space ST position (s, t) on the ST plane that sees the UV rectangle exactly as a node
/// camera does (film = UV rectangle, nu x nv pixels), mapped to world space. Every ray's line crosses the ST plane at
/// (s, t) itself (slab_rule.h: the eye on the ST plane sees the slab).
Camera st_plane_camera(const SlabGeometry& geometry, double s, double t);

struct HeldOutView {
    int i = 0, k = 0;                            ///< node of the held-out camera in the full grid
    int baseline_i = 0, baseline_k = 0;          ///< the nearest kept node (ties to the lower index)
    double psnr = 0, ssim = 0;                   ///< reconstruction vs the real image (RGB)
    double baseline_psnr = 0, baseline_ssim = 0; ///< the nearest kept view, unchanged, vs the real image
};

struct HeldOutReport {
    std::string method;
    Basis basis = Basis::bilinear;
    int kept_ns = 0, kept_nt = 0; ///< nodes of the kept grid
    std::vector<HeldOutView> views;
    double mean_psnr = 0, worst_psnr = 0, mean_ssim = 0;
    double baseline_mean_psnr = 0, baseline_worst_psnr = 0, baseline_mean_ssim = 0;
    double seconds = 0;       ///< wall time of the renders and metrics
    double depth_seconds = 0; ///< of that, the depth estimation (0 without)
    bool estimated_depth = false;
};

/// Holds out every node with odd i or odd k (inside the kept grid's extent), reconstructs its view with `method`
/// (through make_renderer, so unknown names throw) from the even-node light field at the node's own position, and
/// scores it against the held-out node image. Views are rendered one after another, each in parallel on `pool`;
/// the metrics then run in parallel across views.
/// `progress(fraction)` is called from the calling thread.
/// With `estimate_depth`, the kept light field's depth maps are first estimated from the kept views alone
/// (estimate_depth_plane_sweep; the held-out views are never seen) and every view is rendered with DepthSource::stored
/// and `depth_vote_radius` (RenderOptions).
HeldOutReport evaluate_held_out(const LightField& light_field, const std::string& method, Basis basis, WorkerPool& pool,
                                const std::function<void(double fraction)>& progress = {},
                                const std::optional<PlaneSweepOptions>& estimate_depth = std::nullopt,
                                int depth_vote_radius = auto_depth_vote_radius);

} // namespace lumigraph

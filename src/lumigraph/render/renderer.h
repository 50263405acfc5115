// SPDX-License-Identifier: MIT
// The interface every reconstruction method implements, and what a frame cost. Nothing here knows a backend: each
// method declares its own options and counters (renderer_registry.h) and keeps its types to itself.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/depth_origin.h"
#include "lumigraph/render/method_options.h"
#include "lumigraph/render/slab_contrast.h"
#include "lumigraph/render/sum_image.h"

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lumigraph {

class LightField;

/// Where a ray's UV lookups focus: on the UV plane for every node (`plane`, the classic two-plane reconstruction) or
/// at the depth the slab's stored depth maps give the ray (`stored`: depth-corrected, rt only;
/// render/cpu/depth_corrected_reconstruction.h).
enum class DepthSource { plane, stored };

/// The reach of the depth path's vote on each ray's surface, in ST node spacings (RenderOptions::depth_vote_radius;
/// docs/depth.md, "Vote"): 2 suits estimated depth maps (and those of unknown origin); exact (ray-traced) ones place
/// silhouettes closer with 4. auto_depth_vote_radius (0) takes the one that suits the light field's depth maps.
inline constexpr int default_depth_vote_radius = 2, ray_traced_depth_vote_radius = 4, max_depth_vote_radius = 8;
inline constexpr int auto_depth_vote_radius = 0;

/// The vote's radius that suits depth maps of `origin`: ray_traced_depth_vote_radius for ray-traced ones, else
/// default_depth_vote_radius (an estimate's far voters err more, with their longer baselines).
int depth_vote_radius_for(DepthOrigin origin);

/// What a renderer of a share of a light field's ST nodes must know of the whole (distributed rendering).
struct NodeShare {
    /// [slab][k * ns + i]: 1 where the node is this renderer's; its light field holds zeros at the others.
    std::vector<std::vector<std::uint8_t>> owned;
    /// sw: the contrast of each whole slab (its rule for the intermediate resolution reads every node).
    std::vector<SlabContrast> contrasts;

    bool owns(std::size_t slab, std::size_t node) const { return owned[slab][node] != 0; }
};

/// What every method takes, plus the values of the method's own options (validated by make_renderer).
struct RenderOptions {
    Basis basis = Basis::bilinear;
    Rgba8 background{0, 0, 0, 0};           ///< colour of pixels no slab covers
    MethodOptions method{};                 ///< the method's own options by name (renderer_registry.h lists them)
    DepthSource depth = DepthSource::plane; ///< where each node's UV lookup focuses
    /// --depth stored: 1 .. max_depth_vote_radius, or auto_depth_vote_radius (resolved_depth_vote_radius)
    int depth_vote_radius = auto_depth_vote_radius;
    std::shared_ptr<const NodeShare> share{}; ///< null: every node is this renderer's
};

/// Throws lumigraph::Error naming the option where `options` holds a value that no method takes (depth_vote_radius
/// outside 0 .. max_depth_vote_radius, whatever the depth source). Every renderer's factory calls it.
void check_render_options(const RenderOptions& options);

/// options.depth_vote_radius, or where it is auto_depth_vote_radius, the radius that suits `light_field`'s depth maps
/// (depth_vote_radius_for its depth_origin). Every renderer resolves its options with it when it is made.
int resolved_depth_vote_radius(const RenderOptions& options, const LightField& light_field);

/// A method's own per-frame figures by name, in the order it first set them (printed by --stats and bench --json).
class FrameCounters {
  public:
    void add(std::string_view name, double value);
    /// The value of `name`, 0 if the method did not set it.
    double get(std::string_view name) const;
    bool has(std::string_view name) const;
    const std::vector<std::pair<std::string, double>>& entries() const { return m_entries; }

  private:
    std::vector<std::pair<std::string, double>> m_entries;
};

/// What one frame cost. Every render returns it.
struct FrameStats {
    double milliseconds = 0;  ///< from the frame's start to its finished image
    std::int64_t pixels = 0;  ///< film pixels
    std::int64_t covered = 0; ///< of those, covered by some slab (the others got the background)
    FrameCounters counters;   ///< the method's own
};

/// Receives frame `n` of a sequence, in order.
using FrameSink = std::function<void(std::size_t n, const Image& image, const FrameStats& stats)>;

/// Reconstructs images of one light field. Not thread-safe: one caller at a time (it parallelises inside).
class Renderer {
  public:
    virtual ~Renderer() = default;
    virtual const char* method() const = 0;

    /// Renders `camera` (world space) into `out`, resized to the camera's size.
    virtual FrameStats render(const Camera& camera, Image& out) = 0;

    /// The asynchronous form: submit() starts a frame and returns as soon as the method can take another (methods
    /// that overlap frames, as gl's pipes do, keep up to max_in_flight() frames going); collect() returns the oldest
    /// submitted frame, waiting for it. The default renders at collect().
    virtual void submit(const Camera& camera);
    /// False if no frame is pending; otherwise the oldest frame's image and stats.
    virtual bool collect(Image& out, FrameStats& stats);
    virtual std::size_t in_flight() const { return m_submitted.size(); }
    /// Most frames submitted and not yet collected; submit() beyond it throws lumigraph::Error.
    virtual std::size_t max_in_flight() const { return 1; }

    /// Renders `cameras` in order into `sink`, through submit/collect (so overlapped where the method overlaps).
    void render_sequence(const std::vector<Camera>& cameras, const FrameSink& sink);

    /// Distributed rendering: the frame as images of fixed-point sums over this renderer's nodes (sum_image.h), which
    /// add exactly across renderers of disjoint shares (RenderOptions::share). rt and gl: one image, the film; sw: one
    /// per slab, its intermediate (0 x 0 where the slab cannot contribute). Throws lumigraph::Error where the method
    /// has no such form. Fills stats' milliseconds and counters.
    virtual std::vector<SumImage> render_sums(const Camera& camera, FrameStats& stats);
    /// The frame from the totals of every share's render_sums, each resolved (resolve_sums; their covered pixels in
    /// `resolved_covered`): rt and gl move the film into `out`, sw warps the intermediates. Returns the covered pixels.
    virtual std::int64_t finish_sums(const Camera& camera, std::vector<Image>& resolved, std::int64_t resolved_covered,
                                     Image& out);

    /// An image the last frame made besides the frame itself, by name (sw: "intermediate", the sheared image on the
    /// ST plane, paper figure 7a), or nullptr if this method has no such layer or the frame made none.
    virtual const Image* layer(std::string_view name) const {
        (void)name;
        return nullptr;
    }

  private:
    std::deque<Camera> m_submitted; ///< the default's pending cameras
};

} // namespace lumigraph

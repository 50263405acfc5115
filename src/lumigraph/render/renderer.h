// SPDX-License-Identifier: MIT
// The Renderer interface shared by every reconstruction method, and per-frame statistics.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/basis.h"

#include <vector>

namespace lumigraph {

struct RenderOptions {
    Basis basis = Basis::bilinear;
    Rgba8 background{0, 0, 0, 0}; ///< colour of pixels no slab covers
    double sw_scale = 1.0;        ///< sw: multiplies the intermediate resolution its rule picks (docs/architecture.md)
};

/// What one frame cost. Every render call returns it.
struct FrameStats {
    double milliseconds = 0;
    std::vector<int> blocks_per_worker; ///< work-queue items each worker rendered
    double intermediate_ms = 0;         ///< sw: set-up and reconstruction on the ST plane (0 for other methods)
    double warp_ms = 0;                 ///< sw: the warp onto the film plane (0 for other methods)
    long long intermediate_texels = 0;  ///< sw: intermediate texels reconstructed, every slab (0 for other methods)
};

/// Reconstructs images of one light field. Not thread-safe: one frame at a time (it parallelises inside).
class Renderer {
  public:
    virtual ~Renderer() = default;
    virtual const char* method() const = 0;
    /// Renders `camera` (world space) into `out`, resized to the camera's size.
    virtual FrameStats render(const Camera& camera, Image& out) = 0;
    /// The last frame's intermediate image (sw: the sheared image on the ST plane of the first slab that had one,
    /// paper figure 7a), or nullptr for methods without one.
    virtual const Image* intermediate() const { return nullptr; }
};

} // namespace lumigraph

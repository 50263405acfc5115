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
};

/// What one frame cost. Every render call returns it.
struct FrameStats {
    double milliseconds = 0;
    std::vector<int> blocks_per_worker; ///< work-queue items each worker rendered
};

/// Reconstructs images of one light field. Not thread-safe: one frame at a time (it parallelises inside).
class Renderer {
  public:
    virtual ~Renderer() = default;
    virtual const char* method() const = 0;
    /// Renders `camera` (world space) into `out`, resized to the camera's size.
    virtual FrameStats render(const Camera& camera, Image& out) = 0;
};

} // namespace lumigraph

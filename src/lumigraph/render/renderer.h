// SPDX-License-Identifier: MIT
// The Renderer interface shared by every reconstruction method, and per-frame statistics.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/basis.h"

#include <vector>

namespace lumigraph {

/// Options of the object-order GPU method `gl` (docs/gl.md); the other methods ignore them.
struct GlOptions {
    int pipes = 1;                   ///< render contexts, one thread each, nodes dealt along a Hilbert curve
    int tiles = 1;                   ///< every node image split into tiles x tiles UV tiles
    double cache_mb = 64;            ///< texture cache budget per pipe, MiB (the paper's 64 MB)
    int max_texture_objects = 4096;  ///< cap on texture objects per pipe (the paper's 4096)
};

struct RenderOptions {
    Basis basis = Basis::bilinear;
    Rgba8 background{0, 0, 0, 0}; ///< colour of pixels no slab covers
    double sw_scale = 1.0;        ///< sw: multiplies the intermediate resolution its rule picks (docs/architecture.md)
    bool texel_windows = true;    ///< rt, sw: window fetches where they fit; false: gathers (and sw's general warp) only
    GlOptions gl{};
};

/// Texture-cache statistics of one frame in megatexels (2^20 texels), the paper's tables 4 and 5. Tile texels exclude
/// the tiles' one-texel filtering border; uploaded counts what was actually sent, border included.
struct TexelStats {
    double used = 0;     ///< texels of the tiles drawn this frame
    double bound = 0;    ///< of those, already bound to a texture object when the frame started
    double added = 0;    ///< drawn this frame but not in the previous one (the paper's "new")
    double dropped = 0;  ///< drawn in the previous frame but not in this one (the paper's "old")
    double uploaded = 0; ///< texels uploaded to texture objects this frame
    TexelStats& operator+=(const TexelStats& o) {
        used += o.used, bound += o.bound, added += o.added, dropped += o.dropped, uploaded += o.uploaded;
        return *this;
    }
};

/// What one frame cost. Every render call returns it.
struct FrameStats {
    double milliseconds = 0;
    std::vector<int> blocks_per_worker; ///< work-queue items each worker rendered
    double intermediate_ms = 0;         ///< sw: set-up and reconstruction on the ST plane (0 for other methods)
    double warp_ms = 0;                 ///< sw: the warp onto the film plane (0 for other methods)
    long long intermediate_texels = 0;  ///< sw: intermediate texels reconstructed, every slab (0 for other methods)
    long long simd_vectors = 0;         ///< rt, sw: full SIMD vectors computed (sw: both phases)
    long long windowed_vectors = 0;     ///< rt, sw: those that fetched texels by windows instead of gathers
    bool has_texels = false;            ///< methods with a texture cache (gl) fill `texels`
    TexelStats texels;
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

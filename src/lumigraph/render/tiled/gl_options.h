// SPDX-License-Identifier: MIT
// The options of the object-order method `gl` (docs/gl.md): pipes, UV tiles and the texture cache. GL-free, so the
// access analysis (`lumigraph analyze`) takes the same options without a GL build.
#pragma once

#include "lumigraph/render/method_options.h"

#include <vector>

namespace lumigraph {

struct GlOptions {
    int pipes = 1;                  ///< render contexts, one thread each, nodes dealt along a Hilbert curve
    int tiles = 1;                  ///< every node image split into tiles x tiles UV tiles
    double cache_mb = 64;           ///< texture cache budget per pipe, MiB (the paper's 64 MB)
    int max_texture_objects = 4096; ///< cap on texture objects per pipe (the paper's 4096)
    /// 0: each fragment recomputes its ray as rt does and filters four texelFetch()es itself (rt's coverage, 45+ dB);
    /// 1: indices interpolated across each node's quad, UV filtered by the texture unit (docs/gl.md: the bounds).
    bool texture_filter = false;
    /// With texture_filter, where a slab was decoded from S3TC blocks (BC1, BC3) and the GL samples S3TC: upload the
    /// blocks as compressed textures (8x or 4x fewer bytes; the GL's own decoding, within 2 levels of libsquish's)
    /// instead of the decoded samples.
    bool s3tc_textures = true;

    /// The declaration: "pipes" 1..64, "tiles" 1..256, "cache-mb" 1..65536, "max-textures" 1..65536, "texture-filter"
    /// 0|1, "s3tc-textures" 0|1.
    static std::vector<OptionSpec> specs();
    /// The options `values` hold, validated against specs() and completed with the defaults; throws
    /// lumigraph::Error naming the option and value.
    static GlOptions from(const MethodOptions& values);
    /// These options as values by name.
    MethodOptions values() const;
    /// Throws lumigraph::Error naming the option and value if one is outside its spec.
    void validate() const { (void)from(values()); }
};

} // namespace lumigraph

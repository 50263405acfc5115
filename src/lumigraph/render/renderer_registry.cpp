// SPDX-License-Identifier: MIT
// The one place a reconstruction method is chosen by name.
#include "lumigraph/render/renderer_registry.h"

#include "lumigraph/core/error.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/render/cpu/sw_renderer.h"
#ifdef LUMIGRAPH_WITH_GL
#include "lumigraph/render/gl/gl_renderer.h"
#endif

#include <fmt/ranges.h>

namespace lumigraph {

std::vector<std::string> renderer_methods() {
    std::vector<std::string> methods{"rt", "sw"};
#ifdef LUMIGRAPH_WITH_GL
    methods.push_back("gl");
#endif
    return methods;
}

std::unique_ptr<Renderer> make_renderer(std::string_view method, const LightField& light_field,
                                        const RenderOptions& options, WorkerPool& pool) {
    if (method == "rt") return std::make_unique<RtRenderer>(light_field, options, pool);
    if (method == "sw") return std::make_unique<SwRenderer>(light_field, options, pool);
#ifdef LUMIGRAPH_WITH_GL
    if (method == "gl") return std::make_unique<GlRenderer>(light_field, options, pool);
#endif
    fail("--method '{}' is not one of: {}", method, fmt::join(renderer_methods(), ", "));
}

} // namespace lumigraph

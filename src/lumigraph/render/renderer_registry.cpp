// SPDX-License-Identifier: MIT
// The one place a reconstruction method is chosen by name.
#include "lumigraph/render/renderer_registry.h"

#include "lumigraph/core/error.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/render/cpu/sw_renderer.h"

#include <fmt/ranges.h>

namespace lumigraph {

std::vector<std::string> renderer_methods() { return {"rt", "sw"}; }

std::unique_ptr<Renderer> make_renderer(std::string_view method, const LightField& light_field,
                                        const RenderOptions& options, WorkerPool& pool) {
    if (method == "rt") return std::make_unique<RtRenderer>(light_field, options, pool);
    if (method == "sw") return std::make_unique<SwRenderer>(light_field, options, pool);
    fail("--method '{}' is not one of: {}", method, fmt::join(renderer_methods(), ", "));
}

} // namespace lumigraph

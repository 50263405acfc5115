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

const std::vector<MethodSpec>& renderer_methods() {
    static const std::vector<MethodSpec> methods = [] {
        std::vector<MethodSpec> m{rt_method(), sw_method()};
#ifdef LUMIGRAPH_WITH_GL
        m.push_back(gl_method());
#endif
        return m;
    }();
    return methods;
}

std::string renderer_method_names() {
    std::vector<std::string> names;
    for (const MethodSpec& m : renderer_methods()) names.push_back(m.name);
    return fmt::format("{}", fmt::join(names, ", "));
}

const MethodSpec& renderer_method(std::string_view name) {
    for (const MethodSpec& m : renderer_methods())
        if (m.name == name) return m;
    fail("method '{}' is not one of: {}", name, renderer_method_names());
}

std::unique_ptr<Renderer> make_renderer(std::string_view method, const LightField& light_field,
                                        const RenderOptions& options, WorkerPool& pool) {
    check_render_options(options);
    if (options.depth == DepthSource::stored) {
        if (method != "rt" && method != "sw" && method != "gl")
            fail("--depth stored: method '{}' has no depth correction yet; use rt, sw or gl", method);
        if (!light_field.has_depth_maps())
            fail("--depth stored: the light field has no depth maps (make them with `synth --depth` or `lumigraph "
                 "depth`)");
    }
    return renderer_method(method).make(light_field, options, pool);
}

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// What a caller needs to know of a reconstruction method without knowing its type; each method defines its own.
#pragma once

#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/method_options.h"
#include "lumigraph/render/renderer.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lumigraph {

/// What a caller needs to know of a method without knowing its type.
struct MethodSpec {
    std::string name;                ///< "rt", "sw", "gl"
    std::string summary;             ///< one line
    std::vector<OptionSpec> options; ///< the method's own options (RenderOptions::method)
    std::vector<std::string> layers; ///< names Renderer::layer() answers
    /// Builds the renderer; it validates options.method against `options` (resolve_method_options).
    std::function<std::unique_ptr<Renderer>(const LightField&, const RenderOptions&, WorkerPool&)> make;
};

} // namespace lumigraph

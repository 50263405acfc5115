// SPDX-License-Identifier: MIT
// The one place a reconstruction method is chosen by name: each method's description, options and factory.
#pragma once

#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/method_spec.h"
#include "lumigraph/render/renderer.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lumigraph {

/// The methods this build has, in the order `--method` lists them.
const std::vector<MethodSpec>& renderer_methods();

/// "rt, sw, gl": the names of renderer_methods().
std::string renderer_method_names();

/// The method called `name`; throws lumigraph::Error listing the known methods if there is none.
const MethodSpec& renderer_method(std::string_view name);

/// A renderer for `method`; throws lumigraph::Error naming the method, option and value if options.method holds an
/// option the method does not declare or a value outside its spec. `light_field` and `pool` must outlive it.
std::unique_ptr<Renderer> make_renderer(std::string_view method, const LightField& light_field,
                                        const RenderOptions& options, WorkerPool& pool);

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// The one place a reconstruction method is chosen by name.
#pragma once

#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/renderer.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lumigraph {

/// Names of the methods this build has, in the order `--method` lists them.
std::vector<std::string> renderer_methods();

/// A renderer for `method`; throws lumigraph::Error listing the known methods if the name is unknown.
/// `light_field` and `pool` must outlive it.
std::unique_ptr<Renderer> make_renderer(std::string_view method, const LightField& light_field,
                                        const RenderOptions& options, WorkerPool& pool);

} // namespace lumigraph

// SPDX-License-Identifier: MIT
// What a Python lumigraph.LightField and lumigraph.Slab hold.
#pragma once

#include "renderer_cache.h"

#include "lumigraph/lightfield/light_field.h"

#include <memory>

namespace lumigraph::python {

/// lumigraph.LightField: the light field (immutable once made) and the renderers made for it so far. Shared by
/// every slab and samples view taken from it, which keep the light field (and its file mapping) alive.
struct LightFieldHandle {
    std::shared_ptr<const LightField> light_field;
    std::shared_ptr<RendererCache> renderers;

    explicit LightFieldHandle(LightField lf)
        : light_field(std::make_shared<const LightField>(std::move(lf))),
          renderers(std::make_shared<RendererCache>(light_field)) {}
};

/// lumigraph.Slab: one slab of a light field.
struct SlabHandle {
    std::shared_ptr<const LightField> light_field;
    int index = 0;
    const Slab& slab() const { return light_field->slab(index); }
};

} // namespace lumigraph::python

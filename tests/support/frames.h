// SPDX-License-Identifier: MIT
// One frame of a renderer, for tests that compare frames.
#pragma once

#include "lumigraph/render/renderer.h"

namespace lumigraph::test {

/// r.render(c) into a new image; its statistics into `stats` if given.
Image render_frame(Renderer& r, const Camera& c, FrameStats* stats = nullptr);

} // namespace lumigraph::test

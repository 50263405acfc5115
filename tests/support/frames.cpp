// SPDX-License-Identifier: MIT
#include "support/frames.h"

namespace lumigraph::test {

Image render_frame(Renderer& r, const Camera& c, FrameStats* stats) {
    Image out;
    const FrameStats s = r.render(c, out);
    if (stats) *stats = s;
    return out;
}

} // namespace lumigraph::test

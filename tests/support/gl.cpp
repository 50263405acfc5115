// SPDX-License-Identifier: MIT
#include "gl.h"

#ifdef LUMIGRAPH_WITH_GL
#include "lumigraph/render/gl/egl_context.h"
#endif

namespace lumigraph::test {

bool gl_usable(std::string* reason) {
#ifdef LUMIGRAPH_WITH_GL
    // Asked once per process: making a context costs, and the answer does not change.
    static std::string why;
    static const bool usable = lumigraph::gl_available(&why);
    if (!usable && reason) *reason = why;
    return usable;
#else
    if (reason) *reason = "this build has no `gl` (LUMIGRAPH_WITH_GL is OFF)";
    return false;
#endif
}

bool gl_samples_s3tc() {
#ifdef LUMIGRAPH_WITH_GL
    static const bool yes = gl_usable(nullptr) && lumigraph::query_gl_info().s3tc;
    return yes;
#else
    return false;
#endif
}

} // namespace lumigraph::test

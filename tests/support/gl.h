// SPDX-License-Identifier: MIT
// Whether this build and this machine can run `gl`, and the skip that says why not.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace lumigraph::test {

/// True if the build has `gl` and a headless EGL/OpenGL context can be made here; otherwise false and why.
bool gl_usable(std::string* reason);
/// True if gl_usable() and the GL samples S3TC textures (GL_EXT_texture_compression_s3tc).
bool gl_samples_s3tc();

} // namespace lumigraph::test

/// Skips the running test, with the reason, where gl_usable() is false.
#define LUMIGRAPH_SKIP_WITHOUT_GL()                                                                                    \
    do {                                                                                                               \
        std::string lumigraph_gl_reason_;                                                                              \
        if (!::lumigraph::test::gl_usable(&lumigraph_gl_reason_))                                                      \
            GTEST_SKIP() << "no headless EGL/OpenGL here: " << lumigraph_gl_reason_;                                   \
    } while (0)

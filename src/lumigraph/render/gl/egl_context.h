// SPDX-License-Identifier: MIT
// Headless OpenGL 4.5 core contexts through EGL (surfaceless or device platform), no window and no X server.
#pragma once

#include <memory>
#include <string>

namespace lumigraph {

/// What `lumigraph gl-info` prints.
struct GlInfo {
    std::string platform; ///< EGL platform the display came from
    std::string egl_vendor, egl_version;
    std::string vendor, renderer, version, glsl_version;
    int max_texture_size = 0;
    int max_texture_units = 0;
    int max_color_attachments = 0;
    int max_viewport_width = 0, max_viewport_height = 0;
    int egl_devices = 0; ///< EGL devices enumerated (0 if the extension is missing)
    bool s3tc = false;   ///< GL_EXT_texture_compression_s3tc: gl can upload BC1/BC3 blocks as they are
};

/// One OpenGL 4.5 core context on a headless EGL display, made current on the thread that calls make_current().
/// Throws lumigraph::Error with the reason if no display or context can be made.
class EglContext {
  public:
    EglContext();
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void make_current();
    void release_current();
    const std::string& platform() const;

  private:
    struct State;
    std::unique_ptr<State> m_state;
};

/// Vendor, renderer, version and limits of a fresh context (made current on the calling thread, then released).
GlInfo query_gl_info();

/// Whether a headless context can be made here, and if not why (for tests that skip).
bool gl_available(std::string* reason = nullptr);

} // namespace lumigraph

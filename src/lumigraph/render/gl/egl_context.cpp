// SPDX-License-Identifier: MIT
// Headless EGL contexts: the Mesa surfaceless platform first, then the first EGL device, then the default display.
#include "lumigraph/render/gl/egl_context.h"

#include "lumigraph/core/error.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <mutex>
#include <vector>

namespace lumigraph {

namespace {

/// The process's EGL display, made once and shared by every context (one per pipe).
struct Display {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string platform, error;
    int devices = 0;
};

Display make_display() {
    Display d;
    const bool client_ext = epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base");
    if (client_ext && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
        d.display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        d.platform = "surfaceless (EGL_MESA_platform_surfaceless)";
    }
    if (client_ext && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration")) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (eglQueryDevicesEXT(16, devices, &count)) d.devices = count;
        if (d.display == EGL_NO_DISPLAY && count > 0) {
            d.display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
            d.platform = "device (EGL_EXT_platform_device)";
        }
    }
    if (d.display == EGL_NO_DISPLAY) {
        d.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        d.platform = "default display";
    }
    EGLint major = 0, minor = 0;
    if (d.display == EGL_NO_DISPLAY || !eglInitialize(d.display, &major, &minor)) {
        d.error = fmt::format("no EGL display could be initialised (EGL error 0x{:x})", unsigned(eglGetError()));
        d.display = EGL_NO_DISPLAY;
    }
    return d;
}

const Display& display() {
    static std::once_flag once;
    static Display d;
    std::call_once(once, [] { d = make_display(); });
    return d;
}

} // namespace

struct EglContext::State {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::string platform;
};

EglContext::EglContext() : m_state(std::make_unique<State>()) {
    const Display& d = display();
    if (d.display == EGL_NO_DISPLAY) fail("gl: {}", d.error);
    m_state->display = d.display;
    m_state->platform = d.platform;
    if (!eglBindAPI(EGL_OPENGL_API)) fail("gl: eglBindAPI(EGL_OPENGL_API) failed (0x{:x})", unsigned(eglGetError()));
    if (!epoxy_has_egl_extension(d.display, "EGL_KHR_surfaceless_context"))
        fail("gl: the EGL display ({}) lacks EGL_KHR_surfaceless_context", d.platform);
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!epoxy_has_egl_extension(d.display, "EGL_KHR_no_config_context")) {
        const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint n = 0;
        if (!eglChooseConfig(d.display, want, &config, 1, &n) || n < 1) fail("gl: no EGL config with OpenGL");
    }
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    m_state->context = eglCreateContext(d.display, config, EGL_NO_CONTEXT, attributes);
    if (m_state->context == EGL_NO_CONTEXT)
        fail("gl: no OpenGL 4.5 core context on {} (EGL error 0x{:x})", d.platform, unsigned(eglGetError()));
}

EglContext::~EglContext() {
    if (m_state->context != EGL_NO_CONTEXT) {
        if (eglGetCurrentContext() == m_state->context)
            eglMakeCurrent(m_state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(m_state->display, m_state->context);
    }
}

void EglContext::make_current() {
    eglBindAPI(EGL_OPENGL_API);
    if (!eglMakeCurrent(m_state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_state->context))
        fail("gl: eglMakeCurrent failed (0x{:x})", unsigned(eglGetError()));
}

void EglContext::release_current() {
    eglMakeCurrent(m_state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

const std::string& EglContext::platform() const {
    return m_state->platform;
}

GlInfo query_gl_info() {
    EglContext context;
    context.make_current();
    GlInfo info;
    const Display& d = display();
    info.platform = d.platform;
    info.egl_devices = d.devices;
    info.egl_vendor = eglQueryString(d.display, EGL_VENDOR);
    info.egl_version = eglQueryString(d.display, EGL_VERSION);
    auto str = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    info.vendor = str(GL_VENDOR);
    info.renderer = str(GL_RENDERER);
    info.version = str(GL_VERSION);
    info.glsl_version = str(GL_SHADING_LANGUAGE_VERSION);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.max_texture_size);
    glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &info.max_texture_units);
    glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &info.max_color_attachments);
    GLint vp[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
    info.max_viewport_width = vp[0];
    info.max_viewport_height = vp[1];
    info.s3tc = epoxy_has_gl_extension("GL_EXT_texture_compression_s3tc");
    context.release_current();
    return info;
}

bool gl_available(std::string* reason) {
    try {
        EglContext context;
        return true;
    } catch (const Error& e) {
        if (reason) *reason = e.what();
        return false;
    }
}

} // namespace lumigraph

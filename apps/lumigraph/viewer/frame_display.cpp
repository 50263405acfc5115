// SPDX-License-Identifier: MIT
#include "viewer/frame_display.h"

#include "lumigraph/render/gl/gl_program.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <string>

namespace lumigraph::viewer {
namespace {

// A quad from four vertex ids covering `rect` (x0, y0, x1, y1 in clip space); texture row 0 is the image's bottom.
constexpr const char* vertex_source = R"(#version 330 core
uniform vec4 rect;
out vec2 uv;
void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    uv = corner;
    gl_Position = vec4(mix(rect.xy, rect.zw, corner), 0.0, 1.0);
}
)";
// Uncovered pixels (alpha 0) show the dark grey clear colour.
constexpr const char* fragment_source = R"(#version 330 core
uniform sampler2D frame;
in vec2 uv;
out vec4 colour;
void main() {
    vec4 c = texture(frame, uv);
    colour = vec4(mix(vec3(0.12), c.rgb, c.a), 1.0);
}
)";

} // namespace

ScreenRect fit_rect(int width, int height, double aspect) {
    ScreenRect r;
    r.width = std::min(double(width), height * aspect);
    r.height = r.width / aspect;
    r.x = 0.5 * (width - r.width);
    r.y = 0.5 * (height - r.height);
    return r;
}

FrameDisplay::FrameDisplay() {
    m_program = link_gl_program(vertex_source, fragment_source, "view: the window's shader");
    m_rect_location = glGetUniformLocation(m_program, "rect");
    glGenVertexArrays(1, &m_vao);
    glGenTextures(1, &m_texture);
    glBindTexture(GL_TEXTURE_2D, m_texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

FrameDisplay::~FrameDisplay() {
    glDeleteTextures(1, &m_texture);
    glDeleteVertexArrays(1, &m_vao);
    glDeleteProgram(m_program);
}

void FrameDisplay::upload(const Image& image) {
    glBindTexture(GL_TEXTURE_2D, m_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (image.width() != m_width || image.height() != m_height) {
        m_width = image.width();
        m_height = image.height();
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, m_width, m_height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    }
}

void FrameDisplay::draw(int framebuffer_width, int framebuffer_height, const ScreenRect& rect) {
    glViewport(0, 0, framebuffer_width, framebuffer_height);
    glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!has_image() || framebuffer_width <= 0 || framebuffer_height <= 0) return;
    // One texel per pixel shows the frame's own bytes; a reduced-resolution frame is filtered up.
    const bool one_to_one = int(rect.width + 0.5) == m_width && int(rect.height + 0.5) == m_height;
    glBindTexture(GL_TEXTURE_2D, m_texture);
    const GLint filter = one_to_one ? GL_NEAREST : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glUseProgram(m_program);
    const auto clip_x = [&](double x) { return float(2 * x / framebuffer_width - 1); };
    const auto clip_y = [&](double y) { return float(2 * y / framebuffer_height - 1); };
    glUniform4f(m_rect_location, clip_x(rect.x), clip_y(rect.y), clip_x(rect.x + rect.width),
                clip_y(rect.y + rect.height));
    glBindVertexArray(m_vao);
    glDisable(GL_BLEND);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
    glUseProgram(0);
}

} // namespace lumigraph::viewer

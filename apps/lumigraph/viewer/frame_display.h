// SPDX-License-Identifier: MIT
// Puts a rendered frame on screen: one texture, uploaded once per new frame, drawn into the window's rectangle that
// keeps the frame's aspect (filtered when the frame is a reduced-resolution one, nearest at one texel per pixel).
#pragma once

#include "lumigraph/core/image.h"

namespace lumigraph::viewer {

/// Where the frame lies in the window, in framebuffer pixels from the bottom-left corner.
struct ScreenRect {
    double x = 0, y = 0, width = 0, height = 0;
};

/// The largest rectangle of aspect `aspect` (width / height) centred in a `width` x `height` framebuffer.
ScreenRect fit_rect(int width, int height, double aspect);

class FrameDisplay {
  public:
    /// Needs the window's context current.
    FrameDisplay();
    ~FrameDisplay();
    FrameDisplay(const FrameDisplay&) = delete;
    FrameDisplay& operator=(const FrameDisplay&) = delete;

    /// The image shown from now on.
    void upload(const Image& image);
    /// Clears the framebuffer and draws the last upload into `rect` (with the aspect of `aspect` full-size frames).
    void draw(int framebuffer_width, int framebuffer_height, const ScreenRect& rect);
    bool has_image() const { return m_width > 0; }

  private:
    unsigned m_texture = 0, m_program = 0, m_vao = 0;
    int m_width = 0, m_height = 0;
    int m_rect_location = -1;
};

} // namespace lumigraph::viewer

// SPDX-License-Identifier: MIT
// The panel (Dear ImGui with Debian's GLFW and OpenGL 3 back-ends): the readout, a live plot of gl's tile
// statistics, the basis and method choices, the overlay switch, and the slab overlay drawn over the frame.
#pragma once

#include "viewer/frame_display.h"
#include "viewer/panel_readout.h"
#include "viewer/slab_overlay.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace lumigraph::viewer {

/// What the user changed in the panel this redraw (-1: nothing).
struct PanelChoices {
    int basis = -1;  ///< index into all_bases
    int method = -1; ///< index into the method list
    bool overlay_toggled = false;
    std::optional<double> focal_plane_z, aperture; ///< the lens sliders, where moved
};

class Panel {
  public:
    /// Installs ImGui's GLFW callbacks after the window's own (ImGui chains to them).
    explicit Panel(GLFWwindow* window);
    ~Panel();
    Panel(const Panel&) = delete;
    Panel& operator=(const Panel&) = delete;

    /// True if ImGui wants the mouse / keyboard (the pointer is over the panel, a widget is active).
    bool wants_mouse() const;
    bool wants_keyboard() const;

    /// Draws one redraw's overlay (`segments` in film pixels of a `film_width` x `film_height` film shown in
    /// `rect`, framebuffer pixels from the bottom) and, if `visible`, the panel; returns the choices made.
    PanelChoices draw(const PanelReadout& readout, bool visible, const std::vector<std::string>& methods,
                      const std::vector<OverlaySegment>& segments, int film_width, int film_height,
                      const ScreenRect& rect, int framebuffer_height);

  private:
    std::uint64_t m_plotted = 0;                     ///< the last frame whose counters are plotted
    std::deque<float> m_used, m_bound, m_new, m_old; ///< gl's megatexels per frame shown, the last 120
};

} // namespace lumigraph::viewer

// SPDX-License-Identifier: MIT
// The viewer's window: GLFW on X11, an OpenGL core context (entry points through libepoxy), and its input as calls
// on an InputHandler. Only the thread that made it may use it (GLFW's rule), except wake().
#pragma once

#include <string>

struct GLFWwindow;

namespace lumigraph::viewer {

/// What the window reports; called from Window::poll() / wait() on the window thread.
class InputHandler {
  public:
    virtual ~InputHandler() = default;
    /// A key pressed (GLFW key code and modifier bits), not repeats.
    virtual void key_pressed(int key, int mods) = 0;
    virtual void mouse_button(int button, bool pressed) = 0;
    virtual void cursor_moved(double x, double y) = 0;
    virtual void scrolled(double dy) = 0;
};

class Window {
  public:
    /// Opens a `width` x `height` window titled `title`; throws lumigraph::Error with one line if there is no
    /// display or no OpenGL 3.3 core context (it tries 4.5 first).
    Window(int width, int height, const std::string& title, InputHandler& input);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return m_window; }
    bool should_close() const;
    void request_close();
    /// Handles pending input without waiting / waiting at most `seconds` for some.
    void poll();
    void wait(double seconds);
    /// Wakes a wait() from any thread.
    static void wake();
    void swap();
    /// The framebuffer's size in pixels.
    void framebuffer_size(int& width, int& height) const;
    bool key_down(int key) const;
    /// "4.5 (Core Profile) Mesa 22.3.6" and the renderer's name, for the panel.
    std::string gl_version() const;

  private:
    GLFWwindow* m_window = nullptr;
};

/// Why no window can be opened here, or "" if one can: no DISPLAY, or GLFW could not connect to it.
std::string display_problem();

} // namespace lumigraph::viewer

// SPDX-License-Identifier: MIT
#include "viewer/window.h"

#include "lumigraph/core/error.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

namespace lumigraph::viewer {
namespace {

std::string g_glfw_error;

void remember_glfw_error(int code, const char* description) {
    (void)code;
    g_glfw_error = description ? description : "unknown GLFW error";
}

InputHandler& handler_of(GLFWwindow* w) {
    return *static_cast<InputHandler*>(glfwGetWindowUserPointer(w));
}

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
    (void)scancode;
    if (action == GLFW_PRESS) handler_of(w).key_pressed(key, mods);
}
void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
    (void)mods;
    handler_of(w).mouse_button(button, action == GLFW_PRESS);
}
void on_cursor(GLFWwindow* w, double x, double y) {
    handler_of(w).cursor_moved(x, y);
}
void on_scroll(GLFWwindow* w, double dx, double dy) {
    (void)dx;
    handler_of(w).scrolled(dy);
}

bool g_glfw_ready = false;

/// glfwInit until glfwTerminate; the no-display message names the reason GLFW gave.
void init_glfw() {
    if (g_glfw_ready) return;
    glfwSetErrorCallback(remember_glfw_error);
#if GLFW_VERSION_MAJOR > 3 || (GLFW_VERSION_MAJOR == 3 && GLFW_VERSION_MINOR >= 4)
    glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_X11);
#endif
    if (!glfwInit()) fail("{}", g_glfw_error);
    g_glfw_ready = true;
}

} // namespace

std::string display_problem() {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) return "DISPLAY is not set";
    try {
        init_glfw();
    } catch (const Error& e) {
        return std::string("cannot open display '") + display + "' (" + e.what() + ")";
    }
    return {};
}

Window::Window(int width, int height, const std::string& title, InputHandler& input) {
    init_glfw();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    for (const auto& [major, minor] : {std::pair{4, 5}, std::pair{3, 3}}) {
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, major);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, minor);
        m_window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
        if (m_window) break;
    }
    if (!m_window) fail("cannot open an OpenGL 3.3 core window: {}", g_glfw_error);
    glfwSetWindowUserPointer(m_window, &input);
    glfwSetKeyCallback(m_window, on_key);
    glfwSetMouseButtonCallback(m_window, on_mouse_button);
    glfwSetCursorPosCallback(m_window, on_cursor);
    glfwSetScrollCallback(m_window, on_scroll);
    glfwMakeContextCurrent(m_window);
    glfwSwapInterval(1);
}

Window::~Window() {
    glfwDestroyWindow(m_window);
}

bool Window::should_close() const {
    return glfwWindowShouldClose(m_window);
}
void Window::request_close() {
    glfwSetWindowShouldClose(m_window, GLFW_TRUE);
}
void Window::poll() {
    glfwPollEvents();
}
void Window::wait(double seconds) {
    glfwWaitEventsTimeout(seconds);
}
void Window::wake() {
    glfwPostEmptyEvent();
}
void Window::swap() {
    glfwSwapBuffers(m_window);
}
void Window::framebuffer_size(int& width, int& height) const {
    glfwGetFramebufferSize(m_window, &width, &height);
}
bool Window::key_down(int key) const {
    return key >= 0 && glfwGetKey(m_window, key) == GLFW_PRESS;
}

std::string Window::gl_version() const {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(version ? version : "?") + ", " + (renderer ? renderer : "?");
}

} // namespace lumigraph::viewer

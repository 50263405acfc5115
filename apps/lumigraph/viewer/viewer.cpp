// SPDX-License-Identifier: MIT
#include "viewer/viewer.h"

#include "viewer/frame_display.h"
#include "viewer/frame_history.h"
#include "viewer/frame_worker.h"
#include "viewer/motion_resolution.h"
#include "viewer/panel.h"
#include "viewer/path_recorder.h"
#include "viewer/timestamped_name.h"
#include "viewer/view_camera.h"
#include "viewer/window.h"
#include "viewer/window_capture.h"

#include "lumigraph/analysis/frame_stats_json.h"
#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/io/png_write_queue.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <thread>

namespace lumigraph::viewer {
namespace {

/// The window redraws at most this often when vsync does not hold it back (Xvfb has no vertical blank).
constexpr double redraw_hz = 60;

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

/// The default view with the settings' lens.
ViewCamera home_view(const LightField& light_field, const ViewerSettings& s) {
    ViewCamera v = ViewCamera::default_for(light_field, s.fov_deg);
    v.focal_plane_z = s.focal_plane_z;
    v.aperture = s.aperture;
    return v;
}

class Viewer final : public InputHandler {
  public:
    Viewer(const LightField& light_field, const ViewerSettings& s)
        : m_light_field(light_field), m_settings(s), m_home(home_view(light_field, s)), m_view(m_home),
          m_method(s.method), m_basis(s.basis), m_depth(s.depth), m_panel_visible(s.panel), m_overlay(s.overlay),
          m_window(s.width, s.height, "lumigraph view", *this), m_panel(m_window.handle()),
          m_worker(light_field, s.threads, s.options_by_method, s.depth_vote, [] { Window::wake(); }),
          m_recorder(s.output_folder) {
        m_readout.gl_version = m_window.gl_version();
    }

    void run_interactive();
    void run_replay();
    void write_stats() const;

    // InputHandler
    void key_pressed(int key, int mods) override;
    void mouse_button(int button, bool pressed) override;
    void cursor_moved(double x, double y) override;
    void scrolled(double dy) override;

  private:
    void moved() { m_inputs.push_back(Clock::now()); }
    bool moving(Clock::time_point now) const {
        return !m_inputs.empty() && ms_between(m_inputs.back(), now) < MotionResolution::still_after_ms;
    }
    std::string key_of(const std::string& method, Basis basis) const { return method + "/" + basis_name(basis); }
    /// Full-size frame size: the framebuffer's.
    void full_size(int& w, int& h) const;
    void fly(double seconds);
    void request_if_changed(Clock::time_point now);
    /// Takes the newest finished frame onto the texture; true if there was one.
    bool take_frame();
    void redraw();
    void after_swap(bool new_frame);
    void screenshot();
    void message(std::string text) {
        std::printf("%s\n", text.c_str());
        std::fflush(stdout);
        m_readout.message = std::move(text);
    }
    /// The view's camera at w x h as frames show it: without the lens while the depth maps focus each ray.
    Camera shown_camera(int w, int h) const {
        Camera c = m_view.camera(w, h);
        if (m_depth == DepthSource::stored) c.focal_plane_z = 0, c.aperture = 0;
        return c;
    }

    const LightField& m_light_field;
    const ViewerSettings& m_settings;
    const ViewCamera m_home;
    ViewCamera m_view;
    std::string m_method;
    Basis m_basis;
    DepthSource m_depth;
    bool m_panel_visible;
    bool m_overlay = false;
    bool m_capture_window = false;
    bool m_s_flies = true; ///< the last press of S had no Shift or Ctrl
    const Clock::time_point m_started = Clock::now();
    std::uint64_t m_redraws = 0;

    Window m_window;
    Panel m_panel;
    FrameDisplay m_display;
    FrameWorker m_worker;
    PathRecorder m_recorder;
    PngWriteQueue m_writer{
        1, 4, PngEncoding::fast}; ///< replayed frames, encoded off the window thread, as render --path does
    MotionResolution m_motion;
    FrameHistory m_history;
    PanelReadout m_readout;

    int m_drag_button = -1;
    double m_cursor_x = 0, m_cursor_y = 0;
    std::deque<Clock::time_point> m_inputs; ///< view changes not yet answered on screen, oldest first

    FrameRequest m_last_request; ///< the last posted
    bool m_requested = false;
    std::optional<FinishedFrame> m_shown;
    std::optional<double> m_pending_latency;

    std::vector<FrameStats> m_shown_stats; ///< every frame shown, for --stats
    nlohmann::json m_shown_log = nlohmann::json::array();
    std::string m_last_method_ok;
    DepthSource m_last_depth_ok = DepthSource::plane;
};

void Viewer::full_size(int& w, int& h) const {
    m_window.framebuffer_size(w, h);
    w = std::max(w, 1);
    h = std::max(h, 1);
}

void Viewer::key_pressed(int key, int mods) {
    if (key == GLFW_KEY_ESCAPE) return m_window.request_close();
    if (m_panel.wants_keyboard()) return;
    const bool lens_key = key == GLFW_KEY_LEFT_BRACKET || key == GLFW_KEY_RIGHT_BRACKET || key == GLFW_KEY_COMMA ||
                          key == GLFW_KEY_PERIOD;
    if (lens_key && m_depth == DepthSource::stored)
        return message("the depth maps focus each ray: Z turns them off to use the lens");
    switch (key) {
    case GLFW_KEY_R:
        m_view = m_home;
        return moved();
    case GLFW_KEY_1:
    case GLFW_KEY_2:
    case GLFW_KEY_3:
    case GLFW_KEY_4:
        m_basis = all_bases[std::size_t(key - GLFW_KEY_1)];
        return moved();
    case GLFW_KEY_M: {
        const auto& ms = m_settings.methods;
        auto it = std::find(ms.begin(), ms.end(), m_method);
        m_method = (it == ms.end() || it + 1 == ms.end()) ? ms.front() : *(it + 1);
        return moved();
    }
    case GLFW_KEY_S:
        // Plain S flies backwards (WASD); Shift+S writes the frame, Ctrl+S the window as drawn (the panel too).
        m_s_flies = !(mods & (GLFW_MOD_SHIFT | GLFW_MOD_CONTROL));
        if (mods & GLFW_MOD_SHIFT) screenshot();
        if (mods & GLFW_MOD_CONTROL) m_capture_window = true;
        return;
    case GLFW_KEY_P:
        if (m_recorder.recording()) {
            int w, h;
            full_size(w, h);
            m_recorder.add(shown_camera(w, h)); // the view as it is now, even if no frame was asked for it yet
            message(m_recorder.stop());
        } else {
            m_recorder.start();
            message("recording the camera path (P again stops and writes it)");
        }
        return;
    case GLFW_KEY_LEFT_BRACKET:
    case GLFW_KEY_RIGHT_BRACKET:
        // The focal plane moves by 1/20 of slab 0's depth per press.
        m_view.focal_plane_z = lens_focal_step(m_view.focal_plane_z, m_light_field.slab(0).geometry().st_z,
                                               key == GLFW_KEY_RIGHT_BRACKET ? 1 : -1);
        return moved();
    case GLFW_KEY_COMMA:
    case GLFW_KEY_PERIOD:
        m_view.aperture = lens_aperture_step(m_view.aperture, key == GLFW_KEY_PERIOD ? 1 : -1);
        return moved();
    case GLFW_KEY_Z:
        if (!m_light_field.has_depth_maps()) {
            message("Z: this light field has no depth maps (`lumigraph depth FILE` estimates them)");
            return;
        }
        m_depth = m_depth == DepthSource::plane ? DepthSource::stored : DepthSource::plane;
        message(m_depth == DepthSource::stored ? "depth maps on: each ray focused on its surface (no lens)"
                                               : "depth maps off: the UV plane (or the lens) focuses");
        return moved();
    case GLFW_KEY_H:
        m_panel_visible = !m_panel_visible;
        return;
    case GLFW_KEY_O:
        m_overlay = !m_overlay;
        return;
    default:
        return;
    }
}

void Viewer::mouse_button(int button, bool pressed) {
    if (pressed && m_panel.wants_mouse()) return;
    if (pressed && (button == GLFW_MOUSE_BUTTON_LEFT || button == GLFW_MOUSE_BUTTON_RIGHT)) m_drag_button = button;
    if (!pressed && button == m_drag_button) m_drag_button = -1;
}

void Viewer::cursor_moved(double x, double y) {
    const double dx = x - m_cursor_x, dy = y - m_cursor_y;
    m_cursor_x = x;
    m_cursor_y = y;
    if (m_drag_button < 0 || (dx == 0 && dy == 0)) return;
    int w, h;
    full_size(w, h);
    if (m_drag_button == GLFW_MOUSE_BUTTON_LEFT)
        m_view.orbit(dx, dy, h);
    else
        m_view.pan(dx, dy, h);
    moved();
}

void Viewer::scrolled(double dy) {
    if (m_panel.wants_mouse() || dy == 0) return;
    m_view.dolly(dy);
    moved();
}

void Viewer::fly(double seconds) {
    if (m_panel.wants_keyboard()) return;
    const auto axis = [&](int plus, int minus) {
        return (m_window.key_down(plus) ? 1.0 : 0.0) - (m_window.key_down(minus) ? 1.0 : 0.0);
    };
    // S flies back only if it went down without Shift or Ctrl (with them it is a screenshot key).
    const double forward = axis(GLFW_KEY_W, m_s_flies ? GLFW_KEY_S : GLFW_KEY_UNKNOWN),
                 right = axis(GLFW_KEY_D, GLFW_KEY_A), up = axis(GLFW_KEY_E, GLFW_KEY_Q);
    if (forward == 0 && right == 0 && up == 0) return;
    m_view.fly(forward, right, up, std::min(seconds, 0.1));
    moved();
}

void Viewer::request_if_changed(Clock::time_point now) {
    int w, h;
    full_size(w, h);
    const int d = m_settings.reduce_while_moving ? m_motion.divisor(key_of(m_method, m_basis), moving(now)) : 1;
    FrameRequest r;
    r.camera = shown_camera(std::max(1, w / d), std::max(1, h / d));
    r.method = m_method;
    r.basis = m_basis;
    r.depth = m_depth;
    r.divisor = d;
    if (m_requested && same_camera(r.camera, m_last_request.camera) && r.method == m_last_request.method &&
        r.basis == m_last_request.basis && r.depth == m_last_request.depth)
        return;
    if (!m_inputs.empty()) r.input_at = m_inputs.front();
    r.requested_at = now;
    m_last_request = r;
    m_last_request.id = m_worker.request(std::move(r));
    m_requested = true;
    if (m_recorder.recording()) m_recorder.add(shown_camera(w, h));
}

bool Viewer::take_frame() {
    // The newest finished frame first: the renderer an error leaves in place is at least as new as it.
    std::optional<FinishedFrame> f = m_worker.take_newest();
    if (f) {
        m_last_method_ok = f->request.method;
        m_last_depth_ok = f->request.depth;
    }
    if (auto error = m_worker.take_error()) {
        message(*error);
        // The worker kept the renderer it had: the view follows it (the first method if it had none yet).
        m_method = m_last_method_ok.empty() ? m_settings.methods.front() : m_last_method_ok;
        if (!m_last_method_ok.empty()) m_depth = m_last_depth_ok;
        m_requested = false;
    }
    if (!f) return false;
    m_display.upload(f->image);
    m_history.rendered(f->finished_at, f->stats.milliseconds);
    m_motion.observe(key_of(f->request.method, f->request.basis), f->request.divisor, f->stats.milliseconds);
    m_shown = std::move(f);
    return true;
}

void Viewer::redraw() {
    int fw, fh;
    m_window.framebuffer_size(fw, fh);
    ScreenRect rect;
    int film_w = 0, film_h = 0;
    std::vector<OverlaySegment> segments;
    if (m_shown) {
        film_w = m_shown->image.width();
        film_h = m_shown->image.height();
        rect = fit_rect(fw, fh, double(film_w) / std::max(film_h, 1));
        if (m_overlay) segments = slab_overlay(m_light_field, m_shown->request.camera);
    }
    m_display.draw(fw, fh, rect);

    m_readout.method = m_shown ? m_shown->request.method : m_method;
    m_readout.basis = basis_name(m_shown ? m_shown->request.basis : m_basis);
    m_readout.threads = m_worker.thread_count();
    m_readout.rates = m_history.rates(Clock::now());
    m_readout.frame_width = film_w;
    m_readout.frame_height = film_h;
    m_readout.divisor = m_shown ? m_shown->request.divisor : 1;
    m_readout.frame_id = m_shown ? m_shown->request.id : 0;
    m_readout.counters = m_shown ? m_shown->stats.counters.entries() : decltype(m_readout.counters){};
    m_readout.eye = m_shown ? m_shown->request.camera.eye : m_view.eye;
    // The film's centre: Camera::look_at puts the film plane through the look-at point.
    if (m_shown) {
        const Camera& c = m_shown->request.camera;
        m_readout.look_at = c.film_origin + (0.5 * c.width) * c.film_x + (0.5 * c.height) * c.film_y;
    } else {
        m_readout.look_at = m_view.look_at;
    }
    m_readout.overlay = m_overlay;
    m_readout.focal_plane_z = m_view.focal_plane_z;
    m_readout.depth = (m_shown ? m_shown->request.depth : m_depth) == DepthSource::stored ? "stored" : "plane";
    m_readout.aperture = m_view.aperture;
    m_readout.st_z = m_light_field.slab(0).geometry().st_z;
    m_readout.recording = m_recorder.recording();
    const PanelChoices choices =
        m_panel.draw(m_readout, m_panel_visible, m_settings.methods, segments, film_w, film_h, rect, fh);
    if (choices.basis >= 0) {
        m_basis = all_bases[std::size_t(choices.basis)];
        moved();
    }
    if (choices.method >= 0) {
        m_method = m_settings.methods[std::size_t(choices.method)];
        moved();
    }
    if (choices.overlay_toggled) m_overlay = !m_overlay;
    if (choices.focal_plane_z) {
        m_view.focal_plane_z = *choices.focal_plane_z;
        moved();
    }
    if (choices.aperture) {
        m_view.aperture = *choices.aperture;
        moved();
    }
    if (m_capture_window) {
        m_capture_window = false;
        try {
            const std::string name = timestamped_name(m_settings.output_folder, "lumigraph-window", "png");
            write_png(name, read_back_buffer(fw, fh));
            message("window " + name);
        } catch (const Error& e) {
            message(e.what());
        }
    }
}

void Viewer::after_swap(bool new_frame) {
    const Clock::time_point now = Clock::now();
    m_history.redrawn(now);
    ++m_redraws;
    if (!new_frame) return;
    m_history.shown(now);
    const FinishedFrame& f = *m_shown;
    nlohmann::json entry = {{"method", f.request.method},
                            {"basis", basis_name(f.request.basis)},
                            {"width", f.request.camera.width},
                            {"height", f.request.camera.height},
                            {"divisor", f.request.divisor},
                            {"focal_plane_z", f.request.camera.focal_plane_z},
                            {"aperture", f.request.camera.aperture},
                            {"shown_at_s", std::chrono::duration<double>(now - m_started).count()},
                            {"eye", {f.request.camera.eye.x, f.request.camera.eye.y, f.request.camera.eye.z}}};
    if (f.request.input_at) {
        // Input to photon: from the first view change this frame answers to its swap.
        const double ms = ms_between(*f.request.input_at, now);
        entry["input_to_photon_ms"] = ms;
        m_readout.last_input_to_photon_ms = ms;
    }
    // Inputs made before this frame was asked for are answered by it.
    while (!m_inputs.empty() && m_inputs.front() <= f.request.requested_at) m_inputs.pop_front();
    m_shown_log.push_back(std::move(entry));
    m_shown_stats.push_back(f.stats);
}

void Viewer::screenshot() {
    if (!m_shown) return message("no frame to write yet");
    try {
        const std::string name = timestamped_name(m_settings.output_folder, "lumigraph", "png");
        write_png(name, m_shown->image);
        message("screenshot " + name);
    } catch (const Error& e) {
        message(e.what());
    }
}

void Viewer::run_interactive() {
    Clock::time_point last = Clock::now();
    while (!m_window.should_close() && !interrupt_requested()) {
        const Clock::time_point now = Clock::now();
        fly(std::chrono::duration<double>(now - last).count());
        last = now;
        request_if_changed(now);
        const bool new_frame = take_frame();
        redraw();
        m_window.swap();
        after_swap(new_frame);
        // Busy or moving: redraw at the display's rate; idle: sleep until input or a finished frame wakes us.
        const bool active = m_worker.busy() || moving(Clock::now()) || m_drag_button >= 0;
        if (active) {
            const double left = 1.0 / redraw_hz - std::chrono::duration<double>(Clock::now() - now).count();
            if (left > 0)
                m_window.wait(left);
            else
                m_window.poll();
        } else {
            m_window.wait(0.5);
        }
    }
}

void Viewer::run_replay() {
    const auto& cameras = m_settings.replay;
    const auto request = [&](std::size_t i) {
        FrameRequest r;
        r.camera = cameras[i];
        r.method = m_method;
        r.basis = m_basis;
        r.depth = m_depth;
        r.requested_at = Clock::now();
        return m_worker.request(std::move(r));
    };
    std::uint64_t id = request(0);
    for (std::size_t i = 0; i < cameras.size() && !m_window.should_close() && !interrupt_requested();) {
        const Clock::time_point started = Clock::now();
        if (auto error = m_worker.take_error()) fail("view --replay: frame {}: {}", i, *error);
        const bool new_frame = take_frame();
        const bool wanted = new_frame && m_shown->request.id == id;
        // The next camera renders while this frame is drawn and written.
        if (wanted && i + 1 < cameras.size()) id = request(i + 1);
        redraw();
        if (wanted && i + 1 == cameras.size() && !m_settings.window_shot.empty()) {
            int fw, fh;
            m_window.framebuffer_size(fw, fh);
            write_png(m_settings.window_shot, read_back_buffer(fw, fh));
        }
        m_window.swap();
        after_swap(new_frame);
        if (wanted) {
            // The frame on screen now is the one written.
            if (!m_settings.replay_outputs.empty()) m_writer.push(m_settings.replay_outputs[i], m_shown->image);
            ++i;
            continue;
        }
        const double left = 1.0 / redraw_hz - std::chrono::duration<double>(Clock::now() - started).count();
        m_window.wait(std::max(left, 0.0));
    }
    m_writer.finish();
}

void Viewer::write_stats() const {
    if (m_settings.stats_file.empty()) return;
    nlohmann::json j = frame_stats_json(m_shown_stats);
    j["shown"] = m_shown_log;
    j["readout"] = readout_json(m_readout);
    j["session"] = {{"seconds", std::chrono::duration<double>(Clock::now() - m_started).count()},
                    {"redraws", m_redraws},
                    {"shown", m_shown_stats.size()},
                    {"rendered", m_worker.rendered()},
                    {"dropped", m_worker.dropped()}};
    const auto vec = [](const Vec3& v) { return nlohmann::json{v.x, v.y, v.z}; };
    j["view"] = {{"method", m_method},
                 {"basis", basis_name(m_basis)},
                 {"eye", vec(m_view.eye)},
                 {"look_at", vec(m_view.look_at)},
                 {"up", vec(m_view.up)},
                 {"home_eye", vec(m_home.eye)},
                 {"focal_plane_z", m_view.focal_plane_z},
                 {"aperture", m_view.aperture},
                 {"depth", m_depth == DepthSource::stored ? "stored" : "plane"}};
    write_text_atomically(m_settings.stats_file, j.dump(1) + "\n");
}

} // namespace

void run_viewer(const LightField& light_field, const ViewerSettings& settings) {
    Viewer viewer(light_field, settings);
    if (settings.replay.empty())
        viewer.run_interactive();
    else
        viewer.run_replay();
    viewer.write_stats();
    // Ctrl-C in the terminal closes the window like Esc, and exits 130 as every command does.
    throw_if_interrupted("the viewer closed");
}

} // namespace lumigraph::viewer

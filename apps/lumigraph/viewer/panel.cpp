// SPDX-License-Identifier: MIT
#include "viewer/panel.h"
#include "viewer/view_camera.h"

#include "lumigraph/lightfield/basis.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <fmt/core.h>

#include <vector>

namespace lumigraph::viewer {
namespace {

constexpr std::size_t plot_frames = 120;

void push(std::deque<float>& history, double value) {
    history.push_back(float(value));
    if (history.size() > plot_frames) history.pop_front();
}

void plot(const char* label, const std::deque<float>& history) {
    const std::vector<float> values(history.begin(), history.end());
    const std::string overlay = values.empty() ? std::string() : fmt::format("{:.3f}", values.back());
    ImGui::PlotLines(label, values.data(), int(values.size()), 0, overlay.c_str(), 0.0f, FLT_MAX, ImVec2(0, 36));
}

double counter(const PanelReadout& r, const char* name) {
    for (const auto& [n, v] : r.counters)
        if (n == name) return v;
    return 0;
}

bool has_counter(const PanelReadout& r, const char* name) {
    for (const auto& entry : r.counters)
        if (entry.first == name) return true;
    return false;
}

} // namespace

Panel::Panel(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini written into the user's folder
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

Panel::~Panel() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Panel::wants_mouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}
bool Panel::wants_keyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}

PanelChoices Panel::draw(const PanelReadout& r, bool visible, const std::vector<std::string>& methods,
                         const std::vector<OverlaySegment>& segments, int film_width, int film_height,
                         const ScreenRect& rect, int framebuffer_height) {
    PanelChoices choices;
    if (has_counter(r, "used") && r.frame_id != m_plotted) {
        m_plotted = r.frame_id;
        push(m_used, counter(r, "used"));
        push(m_bound, counter(r, "bound"));
        push(m_new, counter(r, "new"));
        push(m_old, counter(r, "old"));
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();

    if (r.overlay && film_width > 0 && film_height > 0) {
        // Film pixels (y up) -> ImGui's coordinates (y down from the window's top).
        ImDrawList* draw = ImGui::GetBackgroundDrawList();
        const double sx = rect.width / film_width, sy = rect.height / film_height;
        const auto to_screen = [&](double x, double y) {
            return ImVec2(float(rect.x + x * sx), float(framebuffer_height - (rect.y + y * sy)));
        };
        const ImU32 colours[3] = {IM_COL32(255, 200, 40, 230), IM_COL32(60, 200, 255, 230),
                                  IM_COL32(255, 255, 255, 70)};
        for (const OverlaySegment& s : segments)
            draw->AddLine(to_screen(s.x0, s.y0), to_screen(s.x1, s.y1), colours[s.kind], s.kind == 2 ? 1.0f : 2.0f);
    }

    if (visible) {
        ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowBgAlpha(0.8f);
        ImGui::Begin("lumigraph", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
        ImGui::Text("method %s   basis %s   depth %s   threads %d", r.method.c_str(), r.basis.c_str(), r.depth.c_str(),
                    r.threads);
        ImGui::Text("frame %dx%d%s", r.frame_width, r.frame_height,
                    r.divisor > 1 ? fmt::format(" (1/{} while moving)", r.divisor).c_str() : "");
        ImGui::Text("last second: median %.1f ms, worst %.1f ms", r.rates.median_ms, r.rates.worst_ms);
        ImGui::Text("frames/s: shown %.1f, rendered %.1f, window %.1f", r.rates.shown_per_s, r.rates.rendered_per_s,
                    r.rates.redraws_per_s);
        if (r.last_input_to_photon_ms > 0) ImGui::Text("input to photon %.1f ms", r.last_input_to_photon_ms);
        ImGui::Text("eye     %.4f, %.4f, %.4f", r.eye.x, r.eye.y, r.eye.z);
        ImGui::Text("look-at %.4f, %.4f, %.4f", r.look_at.x, r.look_at.y, r.look_at.z);
        if (has_counter(r, "used")) {
            ImGui::Text("tiles (MTexels): used %.3f bound %.3f new %.3f old %.3f uploaded %.3f", counter(r, "used"),
                        counter(r, "bound"), counter(r, "new"), counter(r, "old"), counter(r, "uploaded"));
            plot("used", m_used);
            plot("bound", m_bound);
            plot("new", m_new);
            plot("old", m_old);
        }
        int basis = 0;
        for (std::size_t i = 0; i < all_bases.size(); ++i)
            if (r.basis == basis_name(all_bases[i])) basis = int(i);
        for (std::size_t i = 0; i < all_bases.size(); ++i) {
            if (i) ImGui::SameLine();
            if (ImGui::RadioButton(basis_name(all_bases[i]), basis == int(i)) && basis != int(i))
                choices.basis = int(i);
        }
        for (std::size_t i = 0; i < methods.size(); ++i) {
            if (i) ImGui::SameLine();
            if (ImGui::RadioButton(methods[i].c_str(), r.method == methods[i]) && r.method != methods[i])
                choices.method = int(i);
        }
        // The lens: the focal plane from the UV plane's far side to just short of the ST plane (slab space).
        float focal = float(r.focal_plane_z);
        if (ImGui::SliderFloat("focal plane z", &focal, float(-2 * r.st_z), float(0.9 * r.st_z), "%.4f"))
            choices.focal_plane_z = double(focal);
        float aperture = float(r.aperture);
        if (ImGui::SliderFloat("aperture (nodes)", &aperture, 0.0f, 8.0f, "%.2f"))
            choices.aperture = lens_aperture_of_slider(double(aperture));
        bool overlay = r.overlay;
        if (ImGui::Checkbox("slab overlay (ST, UV, nodes)", &overlay)) choices.overlay_toggled = true;
        if (r.recording) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "recording path (P stops)");
        if (!r.message.empty()) ImGui::TextWrapped("%s", r.message.c_str());
        ImGui::TextDisabled(
            "drag: orbit / pan (right)  scroll: dolly  WASD QE: fly  1-4 basis  M method  [ ] focus  , . aperture");
        ImGui::TextDisabled(
            "R reset  Z depth maps  Shift+S frame PNG  Ctrl+S window PNG  P record path  O overlay  H panel  Esc");
        ImGui::TextDisabled("%s", r.gl_version.c_str());
        ImGui::End();
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return choices;
}

} // namespace lumigraph::viewer

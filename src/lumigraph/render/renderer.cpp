// SPDX-License-Identifier: MIT
// The Renderer interface's default sequence and asynchronous forms, and per-frame counters.
#include "lumigraph/render/renderer.h"

#include "lumigraph/core/error.h"
#include "lumigraph/lightfield/light_field.h"

#include <algorithm>

namespace lumigraph {

void check_render_options(const RenderOptions& options) {
    if (options.depth_vote_radius < 0 || options.depth_vote_radius > max_depth_vote_radius)
        fail("--depth-vote {}: the depth vote's radius must be 1 .. {} node spacings, or 0 (from the depth maps' "
             "origin)",
             options.depth_vote_radius, max_depth_vote_radius);
}

int depth_vote_radius_for(DepthOrigin origin) {
    return origin == DepthOrigin::ray_traced ? ray_traced_depth_vote_radius : default_depth_vote_radius;
}

int resolved_depth_vote_radius(const RenderOptions& options, const LightField& light_field) {
    check_render_options(options);
    return options.depth_vote_radius != auto_depth_vote_radius ? options.depth_vote_radius
                                                               : depth_vote_radius_for(light_field.depth_origin());
}

void FrameCounters::add(std::string_view name, double value) {
    for (auto& [n, v] : m_entries)
        if (n == name) {
            v += value;
            return;
        }
    m_entries.emplace_back(std::string(name), value);
}

double FrameCounters::get(std::string_view name) const {
    for (const auto& [n, v] : m_entries)
        if (n == name) return v;
    return 0;
}

bool FrameCounters::has(std::string_view name) const {
    return std::any_of(m_entries.begin(), m_entries.end(), [&](const auto& e) { return e.first == name; });
}

void Renderer::submit(const Camera& camera) {
    if (in_flight() >= max_in_flight())
        fail("{}: {} frames submitted and not collected, at most {}", method(), in_flight(), max_in_flight());
    m_submitted.push_back(camera);
}

bool Renderer::collect(Image& out, FrameStats& stats) {
    if (m_submitted.empty()) return false;
    const Camera camera = m_submitted.front();
    m_submitted.pop_front();
    stats = render(camera, out);
    return true;
}

void Renderer::render_sequence(const std::vector<Camera>& cameras, const FrameSink& sink) {
    Image image;
    FrameStats stats;
    std::size_t next = 0;
    for (std::size_t n = 0; n < cameras.size(); ++n) {
        while (next < cameras.size() && in_flight() < max_in_flight()) submit(cameras[next++]);
        if (!collect(image, stats))
            fail("{}: frame {} of {} was submitted but not returned", method(), n, cameras.size());
        sink(n, image, stats);
    }
}

std::vector<SumImage> Renderer::render_sums(const Camera& camera, FrameStats& stats) {
    (void)camera;
    (void)stats;
    fail("{}: this method cannot render a share of the nodes (distributed rendering)", method());
}

std::int64_t Renderer::finish_sums(const Camera& camera, std::vector<Image>& resolved, std::int64_t resolved_covered,
                                   Image& out) {
    (void)camera;
    if (resolved.size() != 1) fail("{}: finish_sums takes one resolved image, got {}", method(), resolved.size());
    out = std::move(resolved[0]);
    return resolved_covered;
}

} // namespace lumigraph

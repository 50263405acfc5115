// SPDX-License-Identifier: MIT
#include "viewer/frame_history.h"

#include <algorithm>
#include <vector>

namespace lumigraph::viewer {

void FrameHistory::rendered(Clock::time_point at, double ms) {
    m_rendered.push_back({at, ms});
}
void FrameHistory::shown(Clock::time_point at) {
    m_shown.push_back(at);
}
void FrameHistory::redrawn(Clock::time_point at) {
    m_redrawn.push_back(at);
}

void FrameHistory::forget_before(Clock::time_point cutoff) {
    while (!m_rendered.empty() && m_rendered.front().at < cutoff) m_rendered.pop_front();
    while (!m_shown.empty() && m_shown.front() < cutoff) m_shown.pop_front();
    while (!m_redrawn.empty() && m_redrawn.front() < cutoff) m_redrawn.pop_front();
}

FrameRates FrameHistory::rates(Clock::time_point now) {
    forget_before(now - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(window_s)));
    FrameRates r;
    std::vector<double> ms;
    for (const Rendered& f : m_rendered) ms.push_back(f.ms);
    if (!ms.empty()) {
        std::sort(ms.begin(), ms.end());
        r.median_ms = ms[ms.size() / 2];
        r.worst_ms = ms.back();
    }
    r.rendered_per_s = double(m_rendered.size()) / window_s;
    r.shown_per_s = double(m_shown.size()) / window_s;
    r.redraws_per_s = double(m_redrawn.size()) / window_s;
    return r;
}

} // namespace lumigraph::viewer

// SPDX-License-Identifier: MIT
// Terminal progress bar: carriage return and redraw, rate-limited.
#include "lumigraph/core/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace lumigraph {

ProgressBar::ProgressBar(std::string label, std::chrono::milliseconds min_interval)
    : m_label(std::move(label)), m_min_interval(min_interval), m_enabled(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
    finish();
}

void ProgressBar::update(double fraction) {
    if (!m_enabled) return;
    std::lock_guard lock(m_mutex);
    if (m_finished) return;
    const auto now = std::chrono::steady_clock::now();
    if (m_drawn && now - m_last_draw < m_min_interval) return;
    m_last_draw = now;
    draw(fraction);
}

void ProgressBar::finish() {
    if (!m_enabled) return;
    std::lock_guard lock(m_mutex);
    if (m_finished) return;
    m_finished = true;
    draw(1.0);
    std::fputc('\n', stderr);
    std::fflush(stderr);
}

void ProgressBar::draw(double fraction) {
    constexpr int width = 40;
    fraction = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
    const int filled = int(fraction * width);
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : ' ';
    bar[width] = '\0';
    std::fprintf(stderr, "\r%s [%s] %3d%%", m_label.c_str(), bar, int(fraction * 100.0));
    std::fflush(stderr);
    m_drawn = true;
}

} // namespace lumigraph

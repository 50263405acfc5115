// SPDX-License-Identifier: MIT
// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace lumigraph {

/// Redraws "label [#####     ]  42%" in place on stderr at most every `min_interval`. Prints nothing at all when stderr
/// is not a terminal (pipes, logs, tests). update() may be called from any thread; calls are serialised.
class ProgressBar {
  public:
    explicit ProgressBar(std::string label, std::chrono::milliseconds min_interval = std::chrono::milliseconds(100));
    /// Calls finish().
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    /// Reports progress `fraction` in [0, 1] (clamped); redraws if enough time passed since the last redraw.
    void update(double fraction);
    /// Draws 100% and ends the line (once); later updates are ignored.
    void finish();
    /// Whether this bar draws at all (stderr is a terminal).
    bool enabled() const { return m_enabled; }

  private:
    void draw(double fraction);

    std::string m_label;
    std::chrono::milliseconds m_min_interval;
    std::chrono::steady_clock::time_point m_last_draw{};
    bool m_enabled = false;
    bool m_drawn = false;
    bool m_finished = false;
    std::mutex m_mutex;
};

} // namespace lumigraph

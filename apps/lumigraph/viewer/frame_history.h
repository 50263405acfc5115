// SPDX-License-Identifier: MIT
// The panel's figures over the last second: frame times, frames shown and rendered, window redraws.
#pragma once

#include "viewer/frame_worker.h"

#include <deque>

namespace lumigraph::viewer {

/// What the panel reads out about the last second (all figures 0 before anything happened).
struct FrameRates {
    double median_ms = 0;      ///< median render time of the frames finished in the last second
    double worst_ms = 0;       ///< longest of them
    double shown_per_s = 0;    ///< new frames put on screen in the last second
    double rendered_per_s = 0; ///< frames the workers finished in the last second (shown or dropped)
    double redraws_per_s = 0;  ///< the window thread's redraws (its rate) in the last second
};

class FrameHistory {
  public:
    static constexpr double window_s = 1.0;

    void rendered(Clock::time_point at, double ms);
    void shown(Clock::time_point at);
    void redrawn(Clock::time_point at);
    /// The figures over the second before `now`.
    FrameRates rates(Clock::time_point now);

  private:
    struct Rendered {
        Clock::time_point at;
        double ms;
    };
    void forget_before(Clock::time_point cutoff);

    std::deque<Rendered> m_rendered;
    std::deque<Clock::time_point> m_shown, m_redrawn;
};

} // namespace lumigraph::viewer

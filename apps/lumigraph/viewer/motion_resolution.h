// SPDX-License-Identifier: MIT
// The rule for rendering at a reduced resolution while the camera moves and refining when it stops.
#pragma once

#include <map>
#include <string>

namespace lumigraph::viewer {

/// While moving (an input changed the view within the last `still_after_ms`), frames are rendered at 1/d of the
/// window's size per side, d the smallest of 1, 2, 4, 8 whose estimated frame time (the method's last full-size time
/// divided by d^2) is at most `budget_ms`; once still, one full-size frame follows. The estimate is kept per method
/// and basis, from every frame: a frame at divisor d that took t ms says full size takes t d^2.
class MotionResolution {
  public:
    static constexpr double budget_ms = 40;
    static constexpr double still_after_ms = 150;

    /// The divisor for the next frame of `key` (method and basis) while moving; 1 when still.
    int divisor(const std::string& key, bool moving) const;
    /// Records that a frame of `key` at `divisor` took `ms`.
    void observe(const std::string& key, int divisor, double ms);

  private:
    std::map<std::string, double> m_full_ms; ///< estimated full-size frame time by key
};

} // namespace lumigraph::viewer

// SPDX-License-Identifier: MIT
// The render thread behind the window (the paper's master/slave split): it owns the Renderer, takes the newest
// request the window posted, renders it through submit/collect on the worker pool, and keeps the newest finished
// frame for the window. A request posted while another renders replaces any request still waiting, so the workers
// never render a view that is already stale.
#pragma once

#include "lumigraph/core/camera.h"
#include "lumigraph/core/image.h"
#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/renderer.h"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace lumigraph::viewer {

using Clock = std::chrono::steady_clock;

struct FrameRequest {
    Camera camera;
    std::string method;
    Basis basis = Basis::bilinear;
    DepthSource depth = DepthSource::plane;    ///< --depth: the UV plane or the file's depth maps
    int divisor = 1;                           ///< the camera is 1/divisor of the window's size per side
    std::optional<Clock::time_point> input_at; ///< the first input this view answers that no frame shown yet did
    Clock::time_point requested_at;            ///< when the window asked for it
    std::uint64_t id = 0;                      ///< set by FrameWorker::request, increasing
};

struct FinishedFrame {
    FrameRequest request;
    Image image;
    FrameStats stats;
    Clock::time_point finished_at;
};

class FrameWorker {
  public:
    /// `options_by_method` holds each method's own options (MethodOptions); `depth_vote` is every renderer's
    /// RenderOptions::depth_vote_radius; `wake` is called from the render thread after each finished frame or error
    /// (glfwPostEmptyEvent). `light_field` must outlive the worker.
    FrameWorker(const LightField& light_field, int threads, std::map<std::string, MethodOptions> options_by_method,
                int depth_vote, std::function<void()> wake);
    ~FrameWorker();
    FrameWorker(const FrameWorker&) = delete;
    FrameWorker& operator=(const FrameWorker&) = delete;

    /// Posts `request` (replacing a waiting one); returns its id.
    std::uint64_t request(FrameRequest request);
    /// The newest frame finished since the last call, if any; older unseen ones are dropped (counted in dropped()).
    std::optional<FinishedFrame> take_newest();
    /// A renderer that could not be made ("gl: no EGL display ..."), once; the worker keeps the one it had.
    std::optional<std::string> take_error();
    /// True while a request waits or renders.
    bool busy() const;
    int thread_count() const { return m_threads; }
    std::uint64_t rendered() const;
    std::uint64_t dropped() const;

  private:
    void run();

    const LightField& m_light_field;
    const int m_threads;
    const std::map<std::string, MethodOptions> m_options;
    const int m_depth_vote;
    const std::function<void()> m_wake;

    mutable std::mutex m_mutex;
    std::condition_variable m_wanted;
    std::optional<FrameRequest> m_waiting;
    std::optional<FinishedFrame> m_finished;
    std::optional<std::string> m_error;
    bool m_rendering = false;
    bool m_stop = false;
    std::uint64_t m_next_id = 1;
    std::uint64_t m_rendered = 0;
    std::uint64_t m_dropped = 0;
    std::thread m_thread; ///< last: starts after every member above exists
};

} // namespace lumigraph::viewer

// SPDX-License-Identifier: MIT
// PNG files written off the window thread (encoding a 1024x1024 frame takes longer than a redraw), in order.
#pragma once

#include "lumigraph/core/image.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace lumigraph::viewer {

class BackgroundWriter {
  public:
    BackgroundWriter();
    /// Waits for the files queued (errors are dropped here: call finish() to see them).
    ~BackgroundWriter();
    BackgroundWriter(const BackgroundWriter&) = delete;
    BackgroundWriter& operator=(const BackgroundWriter&) = delete;

    /// Queues `image` for write_png(path) (atomic: temporary, then rename).
    void write(std::string path, Image image);
    /// Waits until every queued file is written; rethrows the first failure.
    void finish();

  private:
    void run();

    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<std::pair<std::string, Image>> m_queue;
    bool m_writing = false;
    bool m_stop = false;
    std::exception_ptr m_error;
    std::thread m_thread; ///< last: starts after the members above exist
};

} // namespace lumigraph::viewer

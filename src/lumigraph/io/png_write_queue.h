// SPDX-License-Identifier: MIT
// PNG files written on their own threads while the caller renders the next frames.
#pragma once

#include "lumigraph/core/image.h"
#include "lumigraph/io/png_file.h"

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace lumigraph {

/// A bounded queue of images to write as PNG files (each atomically, as write_png does), drained by its own
/// writer threads in the order pushed. push() blocks while `capacity` images wait, so memory stays bounded when
/// encoding is slower than rendering (those, the ones being written and up to `capacity` spare ones, whose pixels
/// the next copies reuse). A write error is rethrown by the next push() or by finish(); the images
/// pushed after it are not written.
class PngWriteQueue {
  public:
    /// `threads` >= 1 writers, `capacity` >= 1 waiting images.
    PngWriteQueue(int threads, std::size_t capacity, PngEncoding encoding);
    /// Writes what was pushed and joins; a write error here is dropped (call finish() to see it). A caller
    /// unwinding from an interrupt thus still gets every frame it had pushed.
    ~PngWriteQueue();
    PngWriteQueue(const PngWriteQueue&) = delete;
    PngWriteQueue& operator=(const PngWriteQueue&) = delete;

    /// Queues a copy of `image` (made in the pixels of an image already written, where one is spare).
    void push(std::string path, const Image& image);
    /// Queues `image` itself.
    void push(std::string path, Image&& image);
    /// Waits until every pushed image is written; rethrows the first write error.
    void finish();

  private:
    struct Job {
        std::string path;
        Image image;
    };
    void run();
    void rethrow_error_locked();
    /// Blocks until fewer than `capacity` images wait (or a write failed: rethrown).
    void wait_for_room_locked(std::unique_lock<std::mutex>& lock);
    /// Appends the job, unlocks and wakes the writers.
    void enqueue_locked(std::unique_lock<std::mutex>& lock, std::string path, Image image);

    PngEncoding m_encoding;
    std::size_t m_capacity;
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<Job> m_jobs;
    std::vector<Image> m_spare; ///< up to `capacity` written images, their pixels kept for the next copies
    int m_busy = 0;
    bool m_closing = false;
    std::exception_ptr m_error;
    std::vector<std::thread> m_threads;
};

} // namespace lumigraph

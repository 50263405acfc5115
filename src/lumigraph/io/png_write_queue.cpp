// SPDX-License-Identifier: MIT
// The PNG writer threads.
#include "lumigraph/io/png_write_queue.h"

#include "lumigraph/core/error.h"

namespace lumigraph {

PngWriteQueue::PngWriteQueue(int threads, std::size_t capacity, PngEncoding encoding)
    : m_encoding(encoding), m_capacity(capacity < 1 ? 1 : capacity) {
    const int n = threads < 1 ? 1 : threads;
    try {
        for (int i = 0; i < n; ++i) m_threads.emplace_back([this] { run(); });
    } catch (const std::system_error&) {
        if (m_threads.empty()) fail("cannot start a thread to write PNG files");
    }
}

PngWriteQueue::~PngWriteQueue() {
    {
        std::lock_guard lock(m_mutex);
        m_closing = true;
    }
    m_changed.notify_all();
    for (std::thread& t : m_threads) t.join();
}

void PngWriteQueue::rethrow_error_locked() {
    if (m_error) std::rethrow_exception(m_error);
}

void PngWriteQueue::wait_for_room_locked(std::unique_lock<std::mutex>& lock) {
    m_changed.wait(lock, [&] { return m_jobs.size() < m_capacity || m_error; });
    rethrow_error_locked();
}

void PngWriteQueue::enqueue_locked(std::unique_lock<std::mutex>& lock, std::string path, Image image) {
    m_jobs.push_back({std::move(path), std::move(image)});
    lock.unlock();
    m_changed.notify_all();
}

void PngWriteQueue::push(std::string path, const Image& image) {
    std::unique_lock lock(m_mutex);
    wait_for_room_locked(lock);
    Image copy;
    if (!m_spare.empty()) {
        copy = std::move(m_spare.back());
        m_spare.pop_back();
    }
    lock.unlock();
    copy = image; // into a written frame's pixels where there is one: no fresh pages to fault in
    lock.lock();
    rethrow_error_locked();
    enqueue_locked(lock, std::move(path), std::move(copy));
}

void PngWriteQueue::push(std::string path, Image&& image) {
    std::unique_lock lock(m_mutex);
    wait_for_room_locked(lock);
    enqueue_locked(lock, std::move(path), std::move(image));
}

void PngWriteQueue::finish() {
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return (m_jobs.empty() && m_busy == 0) || m_error; });
    rethrow_error_locked();
}

void PngWriteQueue::run() {
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_changed.wait(lock, [&] { return !m_jobs.empty() || m_closing; });
        if (m_jobs.empty() || m_error) return; // closing, or a write failed: nothing more is written
        Job job = std::move(m_jobs.front());
        m_jobs.pop_front();
        ++m_busy;
        lock.unlock();
        m_changed.notify_all(); // room for the next push
        std::exception_ptr error;
        try {
            write_png(job.path, job.image, m_encoding);
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        if (m_spare.size() < m_capacity) m_spare.push_back(std::move(job.image));
        --m_busy;
        if (error && !m_error) m_error = error;
        m_changed.notify_all();
    }
}

} // namespace lumigraph

// SPDX-License-Identifier: MIT
#include "viewer/background_writer.h"

#include "lumigraph/io/png_file.h"

namespace lumigraph::viewer {

BackgroundWriter::BackgroundWriter() : m_thread([this] { run(); }) {}

BackgroundWriter::~BackgroundWriter() {
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [&] { return m_queue.empty() && !m_writing; });
        m_stop = true;
    }
    m_changed.notify_all();
    m_thread.join();
}

void BackgroundWriter::write(std::string path, Image image) {
    {
        std::lock_guard lock(m_mutex);
        m_queue.emplace_back(std::move(path), std::move(image));
    }
    m_changed.notify_all();
}

void BackgroundWriter::finish() {
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [&] { return m_queue.empty() && !m_writing; });
    if (m_error) std::rethrow_exception(std::exchange(m_error, nullptr));
}

void BackgroundWriter::run() {
    for (;;) {
        std::pair<std::string, Image> job;
        bool failed_before = false; // after a failure the rest are dropped: finish() reports the first
        {
            std::unique_lock lock(m_mutex);
            m_changed.wait(lock, [&] { return m_stop || !m_queue.empty(); });
            if (m_queue.empty()) return;
            job = std::move(m_queue.front());
            m_queue.pop_front();
            m_writing = true;
            failed_before = m_error != nullptr;
        }
        std::exception_ptr error;
        try {
            if (!failed_before) write_png(job.first, job.second);
        } catch (...) {
            error = std::current_exception();
        }
        {
            std::lock_guard lock(m_mutex);
            if (error && !m_error) m_error = error;
            m_writing = false;
        }
        m_changed.notify_all();
    }
}

} // namespace lumigraph::viewer

// SPDX-License-Identifier: MIT
// HDF5 identifier ownership and error text.
#include "lumigraph/io/hdf5_handle.h"

namespace lumigraph::detail {
namespace {

std::recursive_mutex& hdf5_mutex() {
    static std::recursive_mutex m;
    return m;
}

herr_t keep_innermost(unsigned n, const H5E_error2_t* e, void* data) {
    if (n == 0 && e && e->desc) *static_cast<std::string*>(data) = e->desc;
    return 0;
}

} // namespace

Hdf5Handle& Hdf5Handle::operator=(Hdf5Handle&& o) noexcept {
    if (this != &o) {
        close();
        m_id = o.m_id;
        m_close = o.m_close;
        o.m_id = H5I_INVALID_HID;
    }
    return *this;
}

bool Hdf5Handle::close() {
    if (m_id < 0) return true;
    const herr_t rc = m_close(m_id);
    m_id = H5I_INVALID_HID;
    return rc >= 0;
}

std::string hdf5_error_text() {
    std::string text;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &text);
    H5Eclear2(H5E_DEFAULT);
    if (text.empty()) return "unknown HDF5 error";
    // A failed write says "file write failed: time = ..., buf = 0x..., error message = 'No space left on
    // device',
    // ...": keep what happened and the system's reason.
    const std::string reason_key = "error message = '";
    const auto reason = text.find(reason_key), colon = text.find(':');
    if (reason != std::string::npos && colon != std::string::npos) {
        const auto begin = reason + reason_key.size(), end = text.find('\'', begin);
        if (end != std::string::npos) return text.substr(0, colon) + ": " + text.substr(begin, end - begin);
    }
    return text;
}

Hdf5Lock::Hdf5Lock() : m_lock(hdf5_mutex()) {
    // A write that failed (disk full) leaves a file HDF5 could not close; its shutdown at exit then flushes
    // it again, prints the error and crashes. Every file we open is closed by its handle, so we skip that
    // shutdown. Only takes effect before HDF5's first call, which this lock normally is.
    static const bool no_shutdown_at_exit = [] { return H5dont_atexit() >= 0; }();
    (void)no_shutdown_at_exit;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

} // namespace lumigraph::detail

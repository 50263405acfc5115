// SPDX-License-Identifier: MIT
// RAII ownership of HDF5 identifiers, HDF5 error text, and the lock that serialises our HDF5 calls.
#pragma once

#include <hdf5.h>

#include <mutex>
#include <string>

namespace lumigraph::detail {

/// Owns one HDF5 identifier (file, group, dataset, attribute, dataspace, datatype or property list).
class Hdf5Handle {
  public:
    using Closer = herr_t (*)(hid_t);
    Hdf5Handle() = default;
    Hdf5Handle(hid_t id, Closer closer) : m_id(id), m_close(closer) {}
    Hdf5Handle(Hdf5Handle&& o) noexcept : m_id(o.m_id), m_close(o.m_close) { o.m_id = H5I_INVALID_HID; }
    Hdf5Handle& operator=(Hdf5Handle&& o) noexcept;
    Hdf5Handle(const Hdf5Handle&) = delete;
    Hdf5Handle& operator=(const Hdf5Handle&) = delete;
    ~Hdf5Handle() { close(); }

    hid_t get() const { return m_id; }
    bool valid() const { return m_id >= 0; }
    /// Closes now; returns false if HDF5 reported a failure (for files: data not flushed).
    bool close();

  private:
    hid_t m_id = H5I_INVALID_HID;
    Closer m_close = nullptr;
};

/// The innermost message on HDF5's error stack (what went wrong first), then clears the stack.
std::string hdf5_error_text();

/// Held while calling HDF5, which is not thread-safe in the serial build. Also turns off HDF5's own error
/// printing.
class Hdf5Lock {
  public:
    Hdf5Lock();

  private:
    std::lock_guard<std::recursive_mutex> m_lock;
};

} // namespace lumigraph::detail

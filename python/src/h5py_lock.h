// SPDX-License-Identifier: MIT
// Keeps h5py out of HDF5 while the module uses HDF5 (open, save), where h5py is loaded in the same process.
#pragma once

#include <pybind11/pybind11.h>

namespace lumigraph::python {

/// While alive, holds h5py's own lock (h5py._objects.phil) if h5py has been imported; does nothing otherwise.
/// Both use the one libhdf5 of the process; h5py takes that lock around its HDF5 calls and releases the GIL inside
/// dataset reads and writes. Without it, the container check forks while an h5py thread may hold HDF5's internal
/// lock, and the child waits on it until its time limit (a false "hung" error). Make and destroy it with the GIL
/// held; waiting for the lock releases the GIL.
class H5pyLock {
  public:
    H5pyLock();
    ~H5pyLock();
    H5pyLock(const H5pyLock&) = delete;
    H5pyLock& operator=(const H5pyLock&) = delete;

  private:
    pybind11::object m_phil;
};

} // namespace lumigraph::python

// SPDX-License-Identifier: MIT
#include "h5py_lock.h"

namespace py = pybind11;

namespace lumigraph::python {

H5pyLock::H5pyLock() {
    const py::dict modules = py::module_::import("sys").attr("modules");
    if (!modules.contains("h5py._objects")) return; // h5py not loaded: nobody else in HDF5 from Python
    py::object phil = modules["h5py._objects"].attr("phil");
    phil.attr("acquire")();
    m_phil = std::move(phil);
}

H5pyLock::~H5pyLock() {
    if (!m_phil) return;
    try {
        m_phil.attr("release")();
    } catch (py::error_already_set& e) {
        e.discard_as_unraisable(__func__);
    }
}

} // namespace lumigraph::python

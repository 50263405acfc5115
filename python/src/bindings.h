// SPDX-License-Identifier: MIT
// The parts of the Python module `lumigraph`, each adding its classes and functions to the module.
#pragma once

#include <pybind11/pybind11.h>

namespace lumigraph::python {

void bind_camera(pybind11::module_& m);
void bind_light_field(pybind11::module_& m);
void bind_render(pybind11::module_& m);
void bind_workflow(pybind11::module_& m);

} // namespace lumigraph::python

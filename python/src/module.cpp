// SPDX-License-Identifier: MIT
// `import lumigraph`: light fields as numpy arrays, cameras, reconstruction, synthesis, import and evaluation.
#include "bindings.h"
#include "call_guard.h"

PYBIND11_MODULE(lumigraph, m) {
    m.doc() = "lumigraph: reconstruct new views from 4D light fields (Lumigraphs).\n\n"
              "Light fields are two-plane slabs whose samples are numpy arrays (nt, ns, nv, nu, 4) of RGBA8;\n"
              "images are numpy arrays (height, width, 4) of uint8 with row 0 at the top. Long calls release the\n"
              "GIL; Ctrl-C stops them with KeyboardInterrupt. Bad input raises ValueError, files that cannot be\n"
              "read or written raise OSError, each with the command line's one-line message.";
    lumigraph::python::remember_main_thread();
    // Types first, so that later signatures name them.
    lumigraph::python::bind_light_field(m);
    lumigraph::python::bind_camera(m);
    lumigraph::python::bind_render(m);
    lumigraph::python::bind_workflow(m);
    m.def("_calls_under_way", &lumigraph::python::interrupt_scopes,
          "How many calls are running library work without the GIL now (a test hook: Ctrl-C reaches them).");
}

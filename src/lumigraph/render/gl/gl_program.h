// SPDX-License-Identifier: MIT
// A GLSL program from a vertex and a fragment shader, in the context current on the calling thread.
#pragma once

#include <string_view>

namespace lumigraph {

/// The linked program's name; throws lumigraph::Error starting with `what` and holding the compiler's or linker's
/// log if a shader does not compile or the program does not link.
unsigned link_gl_program(const char* vertex_source, const char* fragment_source, std::string_view what);

} // namespace lumigraph

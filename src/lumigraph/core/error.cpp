// SPDX-License-Identifier: MIT
// Failed invariants abort with both values printed: they are bugs, not bad input.
#include "lumigraph/core/error.h"

#include <cstdio>
#include <cstdlib>

namespace lumigraph::detail {

void check_failed(const char* file, int line, const std::string& what) {
    std::fprintf(stderr, "lumigraph: internal error at %s:%d: %s\n", file, line, what.c_str());
    std::abort();
}

} // namespace lumigraph::detail

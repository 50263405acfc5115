// SPDX-License-Identifier: MIT
// libFuzzer target: the Stanford archive's file names (out_RR_CC_Y_X.ext), parsed by parse_stanford_name.
#include "lumigraph/io/import/stanford_import.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace lumigraph;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string name(reinterpret_cast<const char*>(data), size);
    const std::optional<StanfordName> parsed = parse_stanford_name(name);
    // A parsed name has indices and a camera position the importer can use as they are.
    if (parsed && (parsed->row < 0 || parsed->col < 0 || !std::isfinite(parsed->x) || !std::isfinite(parsed->y))) {
        std::fprintf(stderr, "stanford_name_fuzzer: accepted row %d col %d y %g x %g\n", parsed->row, parsed->col,
                     parsed->y, parsed->x);
        std::abort();
    }
    return 0;
}

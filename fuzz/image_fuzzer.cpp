// SPDX-License-Identifier: MIT
// libFuzzer target: read_image on arbitrary bytes (PNG and JPEG decoders, truncated and corrupt files).
#include "fuzz_file.h"

#include "lumigraph/core/error.h"
#include "lumigraph/io/image_file.h"

#include <cstdio>
#include <cstdlib>

using namespace lumigraph;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& path = fuzz::write_scratch_file(data, size, "");
    try {
        const Image image = read_image(path);
        if (image.width() < 1 || image.height() < 1) {
            std::fprintf(stderr, "image_fuzzer: read_image returned an empty image\n");
            std::abort();
        }
    } catch (const Error&) {
    }
    return 0;
}

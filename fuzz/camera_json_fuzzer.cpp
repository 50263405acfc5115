// SPDX-License-Identifier: MIT
// libFuzzer target: camera JSON (both forms) and camera-path JSON, from the file readers down to
// camera_from_json.
#include "fuzz_file.h"

#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>

using namespace lumigraph;

namespace {

// A parsed camera must survive its own film-plane form exactly (camera_to_json is documented to round-trip).
void check_round_trip(const Camera& c) {
    Camera back;
    try {
        back = camera_from_json(camera_to_json(c), "round trip");
    } catch (const Error& e) {
        std::fprintf(stderr, "camera_json_fuzzer: a parsed camera does not parse back: %s\n", e.what());
        std::abort();
    }
    if (!(back.eye == c.eye && back.film_origin == c.film_origin && back.film_x == c.film_x &&
          back.film_y == c.film_y && back.width == c.width && back.height == c.height)) {
        std::fprintf(stderr, "camera_json_fuzzer: the camera changed in a round trip\n");
        std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& path = fuzz::write_scratch_file(data, size, ".json");
    try {
        check_round_trip(read_camera_file(path));
    } catch (const Error&) {
    }
    try {
        for (const Camera& c : read_camera_path_file(path)) check_round_trip(c);
    } catch (const Error&) {
    }
    return 0;
}

// SPDX-License-Identifier: MIT
// libFuzzer target: the HCI benchmark's parameters.cfg (INI), parsed by read_hci_parameters.
#include "fuzz_file.h"

#include "lumigraph/core/error.h"
#include "lumigraph/io/import/hci_import.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace lumigraph;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& path = fuzz::write_scratch_file(data, size, ".cfg");
    try {
        const HciParameters p = read_hci_parameters(path);
        // Documented: every value positive and finite, counts integers.
        if (!(p.focal_length_mm > 0 && p.sensor_size_mm > 0 && p.baseline_mm > 0 && p.focus_distance_m > 0 &&
              std::isfinite(p.focal_length_mm) && std::isfinite(p.sensor_size_mm) && std::isfinite(p.baseline_mm) &&
              std::isfinite(p.focus_distance_m) && p.resolution_x > 0 && p.resolution_y > 0 && p.cams_x > 0 &&
              p.cams_y > 0)) {
            std::fprintf(stderr, "hci_parameters_fuzzer: accepted a non-positive or non-finite value\n");
            std::abort();
        }
        (void)hci_z_of_disparity(p, hci_disparity_of_z(p, 0.5));
    } catch (const Error&) {
    }
    return 0;
}

// SPDX-License-Identifier: MIT
// libFuzzer target: the generic grid importer's grid.json, scanned by scan_grid from a folder that holds only
// it.
#include "lumigraph/core/error.h"
#include "lumigraph/io/import/grid_import.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace lumigraph;
namespace fs = std::filesystem;

namespace {

// One scratch folder per process, removed at exit.
struct ScratchFolder {
    fs::path path;
    ScratchFolder() {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/lumigraph_grid_fuzz_XXXXXX";
        if (!::mkdtemp(pattern.data())) {
            std::perror("grid_json_fuzzer: cannot make a scratch folder");
            std::abort();
        }
        path = pattern;
    }
    ~ScratchFolder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ScratchFolder folder;
    std::ofstream(folder.path / grid_description_name, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), std::streamsize(size));
    try {
        const CameraGrid grid = scan_grid(folder.path.string());
        if (grid.views.empty() || grid.ns < 2 || grid.nt < 2) {
            std::fprintf(stderr, "grid_json_fuzzer: accepted a grid of %dx%d with %zu views\n", grid.ns, grid.nt,
                         grid.views.size());
            std::abort();
        }
        if (grid.uv_extent) (void)grid.uv_extent(64, 48);                 // the UV rectangle for some image size
        if (grid.parallel_axes && grid.parallel_axes->focus_distance > 0) // the common view of 64x48 images
            (void)parallel_axis_slab(grid.st, grid.ns, grid.nt, 64, 48, *grid.parallel_axes);
    } catch (const Error&) {
    }
    return 0;
}
